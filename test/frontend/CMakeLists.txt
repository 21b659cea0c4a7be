sinew_test(NAME frontend_tests
  SOURCES legacy_test.cpp language_test.cpp examples_test.cpp imports_test.cpp robustness_test.cpp limits_test.cpp
  DEPS sinew::frontend)
