# Fuzzing: the pipelines shared by the fuzzers and the replay test, the replay test itself
# (always built, with any compiler), and the libFuzzer targets (only with -DSINEW_FUZZ=ON and
# clang: `cmake --preset fuzz`, then `cmake --build --preset fuzz --target fuzz_parse fuzz_compile fuzz_fast_path
# fuzz_pipeline`).
# The syntax tree as text, for comparing the plain-line scanner with the grammar (also used by
# test/grammar/fast_path_test.cpp).
add_library(sinew_tree_dump STATIC tree_dump.cpp)
target_link_libraries(sinew_tree_dump PUBLIC sinew::grammar sinew::support)
target_include_directories(sinew_tree_dump PUBLIC ${PROJECT_SOURCE_DIR})  # test/fuzz/*.hpp
sinew_warnings(sinew_tree_dump)

add_library(sinew_fuzz_inputs STATIC fuzz_inputs.cpp)
target_link_libraries(sinew_fuzz_inputs PUBLIC sinew::engine sinew::frontend sinew::lint sinew::ir
                                               sinew::support sinew_tree_dump)
sinew_warnings(sinew_fuzz_inputs)

sinew_test(NAME fuzz_replay_tests SOURCES replay_test.cpp DEPS sinew_fuzz_inputs)

if(SINEW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SINEW_FUZZ needs clang (libFuzzer); use the `fuzz` preset")
  endif()
  # Coverage instrumentation for the code under test, so libFuzzer sees its branches.
  foreach(lib sinew_support sinew_grammar sinew_ir sinew_lint sinew_frontend sinew_runtime sinew_engine
              sinew_fuzz_inputs)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  foreach(target fuzz_parse fuzz_compile fuzz_fast_path fuzz_pipeline)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE sinew_fuzz_inputs)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    sinew_warnings(${target})
  endforeach()
endif()
