# One golden test: cmake -DSINEW=<binary> -DFILE=<relative .sinew path> -DWORK=<dir> -P this.
# Run from the project root. Sidecars beside FILE:
#   FILE.stderr  `sinew check FILE --color=never` stderr (required)
#   FILE.json    the same with --diagnostics-format json (stderr), if the sidecar exists
#   FILE.sarif   the same with --diagnostics-format sarif (stderr), if the sidecar exists
#   FILE.ir      `sinew ir FILE` stdout, if the sidecar exists
#   FILE.out     `sinew run FILE --format table` stdout, then a line `% exit: N`, if it exists
#   FILE.runerr  the same run's stderr (its run-time diagnostics), if it exists
# Option lines: see below. The fail_ rule: a file named
# fail_*.sinew must make check report an error (exit 1 or 2); any other must not (exit 0).
# With the environment variable SINEW_BLESS=1 the sidecars are rewritten (.stderr is created).
cmake_minimum_required(VERSION 3.25)
set(bless "$ENV{SINEW_BLESS}")
set(failures "")

# `% args: ...` on the first line adds options to every command; `% run-args: ...` on one of
# the first two lines adds options to `sinew run` only (e.g. --solver, which check lacks).
file(STRINGS "${FILE}" head_lines LIMIT_COUNT 2)
set(extra_args "")
set(run_args "")
set(first_line "")
if(head_lines)  # an empty model file has no first line
  list(GET head_lines 0 first_line)
endif()
if(first_line MATCHES "^% args:(.*)$")
  separate_arguments(extra_args UNIX_COMMAND "${CMAKE_MATCH_1}")
endif()
foreach(line IN LISTS head_lines)
  if(line MATCHES "^% run-args:(.*)$")
    separate_arguments(run_args UNIX_COMMAND "${CMAKE_MATCH_1}")
  endif()
endforeach()

# Runs sinew and compares (or blesses) one captured stream with one sidecar.
function(golden sidecar stream)
  execute_process(COMMAND ${SINEW} ${ARGN} ${extra_args}
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(stream STREQUAL "stdout+exit")
    set(actual "${out}% exit: ${rc}\n")
  elseif(stream STREQUAL "stdout")
    set(actual "${out}")
  else()
    set(actual "${err}")
  endif()
  set(last_rc "${rc}" PARENT_SCOPE)
  if(bless STREQUAL "1")
    file(WRITE "${sidecar}" "${actual}")
    return()
  endif()
  if(NOT EXISTS "${sidecar}")
    set(failures "${failures}missing sidecar ${sidecar} (bless with SINEW_BLESS=1)\n" PARENT_SCOPE)
    return()
  endif()
  file(READ "${sidecar}" expected)
  if(NOT actual STREQUAL expected)
    get_filename_component(leaf "${sidecar}" NAME)
    file(MAKE_DIRECTORY "${WORK}")
    file(WRITE "${WORK}/${leaf}.actual" "${actual}")
    execute_process(COMMAND diff -u "${sidecar}" "${WORK}/${leaf}.actual" OUTPUT_VARIABLE d)
    set(failures "${failures}${sidecar} differs:\n${d}\n" PARENT_SCOPE)
  endif()
endfunction()

golden("${FILE}.stderr" stderr check ${FILE} --color=never)
set(check_rc "${last_rc}")
get_filename_component(leaf "${FILE}" NAME)
if(leaf MATCHES "^fail_")
  if(check_rc EQUAL 0)
    set(failures "${failures}fail_ rule: ${FILE} must produce an error, but check exited 0\n")
  endif()
elseif(NOT check_rc EQUAL 0)
  set(failures "${failures}fail_ rule: ${FILE} is not a fail_ file but check exited ${check_rc}\n")
endif()

foreach(format json sarif)
  if(EXISTS "${FILE}.${format}")
    golden("${FILE}.${format}" stderr check ${FILE} --color=never --diagnostics-format ${format})
  endif()
endforeach()
if(EXISTS "${FILE}.ir")
  golden("${FILE}.ir" stdout ir ${FILE} --color=never)
endif()
if(EXISTS "${FILE}.out")
  golden("${FILE}.out" stdout+exit run ${FILE} --format table --color=never ${run_args})
endif()
if(EXISTS "${FILE}.runerr")
  golden("${FILE}.runerr" stderr run ${FILE} --format table --color=never ${run_args})
endif()

if(failures)
  message(FATAL_ERROR "golden ${FILE}:\n${failures}")
endif()
