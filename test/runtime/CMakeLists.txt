# runtime tests: closed-form mechanics, laws, wrapping, node kinds, the Newton solver.
sinew_test(NAME runtime_tests
  SOURCES closed_form_test.cpp laws_test.cpp wrap_test.cpp
  DEPS sinew::runtime)
