sinew_test(NAME lint_tests
  SOURCES topology_test.cpp geometry_test.cpp definitions_test.cpp mechanism_test.cpp
          suppress_test.cpp
  DEPS sinew::lint)
