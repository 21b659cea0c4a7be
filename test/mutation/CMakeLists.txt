# The mutation test of issue 14 (test/mutation/README.md): seeded mutants of every example and
# golden through the sinew binary, under a time and a memory limit. A bounded subset here; the
# long campaign is `run_mutants.py --count 10000` by hand (docs/robustness.md).
if(NOT TARGET sinew)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  return()
endif()

# The time limit is generous: a generated submodel tree runs into the memory limit of
# elaboration (512 MiB of entities) after a few seconds, more on the loaded 2-core machine.
# A sanitizer build is ~10x slower and its shadow memory defeats RLIMIT_AS: fewer mutants, a
# longer time limit, no address-space limit (run_mutants.py --asan).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
  set(sinew_mutation_default 100)
  set(sinew_mutation_args --asan --timeout 300)
  set(sinew_mutation_asan ON)
else()
  set(sinew_mutation_default 400)
  set(sinew_mutation_args --timeout 60 --mem-mb 2048)
  set(sinew_mutation_asan OFF)
endif()
set(SINEW_MUTATION_COUNT ${sinew_mutation_default} CACHE STRING "mutants of the mutation CTest")

add_test(NAME mutation_smoke
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_mutants.py
                 --binary $<TARGET_FILE:sinew> --root ${PROJECT_SOURCE_DIR} --seed 20261217
                 --count ${SINEW_MUTATION_COUNT} --jobs 2 --keep ${CMAKE_CURRENT_BINARY_DIR}/failures
                 ${sinew_mutation_args})
set_tests_properties(mutation_smoke PROPERTIES TIMEOUT 600 PROCESSORS 2 LABELS mutation)

# The blow-ups of issue 14 (a submodel tree, mirrors of mirrors, 10^5 `}`, 3,000 imports, a
# 2 GB file), generated at run time: each a diagnostic with its code, within seconds.
add_test(NAME mutation_limits
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/limits_test.py
                 $<TARGET_FILE:sinew> ${CMAKE_CURRENT_BINARY_DIR}/limits
                 $<$<BOOL:${sinew_mutation_asan}>:--asan>)
set_tests_properties(mutation_limits PROPERTIES TIMEOUT 600 LABELS mutation)

# The elaboration memory limit against real peak RSS (wide loops, submodel trees, mirrors of
# mirrors, under and past the limit): E0320 exactly when past it, the peak within 25 % of it.
add_test(NAME mutation_memory
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/memory_test.py
                 $<TARGET_FILE:sinew> ${CMAKE_CURRENT_BINARY_DIR}/memory
                 $<$<BOOL:${sinew_mutation_asan}>:--asan>)
set_tests_properties(mutation_memory PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS mutation)
