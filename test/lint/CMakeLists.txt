sinew_test(NAME lint_tests
  SOURCES topology_test.cpp geometry_test.cpp definitions_test.cpp mechanism_test.cpp
          suppress_test.cpp registry_test.cpp stiffness_scale_test.cpp
  DEPS sinew::lint)

# The project lint config (.sinew-lint.json) is the engine's.
sinew_test(NAME lint_config_tests
  SOURCES config_test.cpp
  DEPS sinew::engine)
