sinew_test(NAME support_tests
  SOURCES source_test.cpp diagnostics_test.cpp render_test.cpp
  DEPS sinew::support)
