# Driver pieces that need no frontend or runtime: results, -W parsing, output, solver diagnostics.
sinew_test(NAME cli_tests
  SOURCES results_test.cpp warning_flags_test.cpp
  DEPS sinew::report nlohmann_json::nlohmann_json)

# The binary itself on hostile input (built only once the sinew executable exists).
if(TARGET sinew)
  sinew_test(NAME cli_robustness_tests
    SOURCES robustness_test.cpp
    DEPS sinew::support)
  target_compile_definitions(cli_robustness_tests PRIVATE SINEW_BINARY="$<TARGET_FILE:sinew>")
  add_dependencies(cli_robustness_tests sinew)
  # -o on FIFOs, devices, /dev/stdout, symlinks, under a file-size limit; stale temporaries.
  sinew_test(NAME cli_output_tests
    SOURCES output_test.cpp)
  target_compile_definitions(cli_output_tests PRIVATE SINEW_BINARY="$<TARGET_FILE:sinew>")
  add_dependencies(cli_output_tests sinew)
endif()

# docs/ci.md's pipeline step, run as a pipeline runs it (scripts/lint-models).
if(TARGET sinew)
  add_test(NAME cli_lint_models_step
           COMMAND ${CMAKE_COMMAND} -DSINEW=$<TARGET_FILE:sinew> -DROOT=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/lint_models
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/lint_models_test.cmake)
endif()

# sinew check as CI runs it: many files, SARIF validated against test/schema/ (python3 and
# python3-jsonschema, see scripts/install-deps), -Werror, the stdlib, internal errors.
find_package(Python3 COMPONENTS Interpreter)
if(TARGET sinew AND Python3_Interpreter_FOUND)
  add_test(NAME cli_check_ci
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_test.py
                   $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/check_ci)
endif()

# sinew compare as a general command: a model that is not the paper's, findings as data, E0032.
if(TARGET sinew AND Python3_Interpreter_FOUND)
  add_test(NAME cli_compare
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_test.py
                   $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/compare)
endif()

# newton's --tolerance on run, svg and batch (and a spec's tolerance_N), the floor rule of S7005.
if(TARGET sinew AND Python3_Interpreter_FOUND)
  add_test(NAME cli_tolerance
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tolerance_test.py
                   $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tolerance)
endif()

# Straight series chains with one near-rigid element (1e18-1e27 Pa), loaded along them: 100
# seeded ones and the reviewer's in stiff_chain/: not converged (exit 3), or every tension the
# load and the reaction balancing it (never a residual the size of the load called converged).
if(TARGET sinew AND Python3_Interpreter_FOUND)
  add_test(NAME cli_stiff_chain
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stiff_chain_test.py
                   $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/stiff_chain)
endif()

# --expansion-limit and --memory-limit on check, run and batch (E0320 names them).
if(TARGET sinew AND Python3_Interpreter_FOUND)
  add_test(NAME cli_limits
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/limits_test.py
                   $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/limits)
endif()

# sinew fmt: one layout, idempotent, the IR unchanged, over every model file and messy layouts.
# Under ASan: one messy layout of every 4th file (each sanitized run is ~10x slower).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
  set(sinew_fmt_test_args 1 4)
endif()
if(TARGET sinew AND Python3_Interpreter_FOUND)
  add_test(NAME cli_fmt
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fmt_test.py
                   $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/fmt
                   ${sinew_fmt_test_args})
  set_tests_properties(cli_fmt PROPERTIES TIMEOUT 900)
endif()

# sinew completion: bash/zsh/fish scripts parse and name every option; the man page renders.
if(TARGET sinew AND Python3_Interpreter_FOUND)
  add_test(NAME cli_completion
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.py
                   $<TARGET_FILE:sinew> ${CMAKE_CURRENT_BINARY_DIR}/completion)
endif()

# run --sensitivities on the extensor: params against re-solves with --set, keys, table, relax.
if(TARGET sinew AND Python3_Interpreter_FOUND)
  add_test(NAME cli_sensitivities
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sensitivities_test.py
                   $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR})
endif()

# Issue 18's tables: `case w[i]` in loops, batch --table NAME against run --format json over a
# family of models, sweep --format svg (well formed, its points the sweep's numbers).
if(TARGET sinew AND Python3_Interpreter_FOUND)
  add_test(NAME cli_tables
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tables_test.py
                   $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tables)
endif()

# Issue 18's re-solved posture sweeps (`sinew sweep --solve`): closed forms over a pulley with
# a slack strand and a free junction, the formats against each other, a posture not held.
if(TARGET sinew AND Python3_Interpreter_FOUND)
  add_test(NAME cli_sweep_solved
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_solved_test.py
                   $<TARGET_FILE:sinew> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sweep_solved)
endif()
