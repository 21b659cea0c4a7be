sinew_test(NAME ir_tests
  SOURCES verify_test.cpp print_test.cpp json_test.cpp
  DEPS sinew::ir sinew::support nlohmann_json::nlohmann_json)
