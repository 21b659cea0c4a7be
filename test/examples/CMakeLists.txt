# Every examples/**/*.sinew compiles cleanly, verifies, solves with both solvers (which agree
# within relax's 0.25 N threshold) and matches its .expected.json sidecar where one exists.
if(TARGET sinew_frontend AND TARGET sinew_runtime)
  sinew_test(NAME examples_tests
    SOURCES examples_test.cpp
    DEPS sinew::frontend sinew::runtime sinew::ir sinew::support nlohmann_json::nlohmann_json)
endif()
