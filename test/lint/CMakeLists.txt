sinew_test(NAME lint_tests
  SOURCES topology_test.cpp geometry_test.cpp definitions_test.cpp mechanism_test.cpp
          suppress_test.cpp registry_test.cpp stiffness_scale_test.cpp
  DEPS sinew::lint)

# The project config lives in cli/ (it reads files and JSON) but is the lint engineer's; its
# source is compiled here so that it is tested without the whole driver.
sinew_test(NAME lint_config_tests
  SOURCES config_test.cpp ${PROJECT_SOURCE_DIR}/cli/lint_config.cpp
  DEPS sinew::support nlohmann_json::nlohmann_json)
