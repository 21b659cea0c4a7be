# Driver pieces that need no frontend or runtime: results, -W parsing, output, solver diagnostics.
sinew_test(NAME cli_tests
  SOURCES results_test.cpp warning_flags_test.cpp
  DEPS sinew::cli nlohmann_json::nlohmann_json)

# The binary itself on hostile input (built only once the sinew executable exists).
if(TARGET sinew)
  sinew_test(NAME cli_robustness_tests
    SOURCES robustness_test.cpp
    DEPS sinew::support)
  target_compile_definitions(cli_robustness_tests PRIVATE SINEW_BINARY="$<TARGET_FILE:sinew>")
  add_dependencies(cli_robustness_tests sinew)
endif()
