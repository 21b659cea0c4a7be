# runtime tests: closed-form mechanics, laws, wrapping, node kinds, the Newton solver.
sinew_test(NAME runtime_tests
  SOURCES closed_form_test.cpp laws_test.cpp wrap_test.cpp mechanics_test.cpp newton_test.cpp
          factor_test.cpp strategy_test.cpp property_test.cpp
          property_wrap_test.cpp slack_test.cpp setup_test.cpp wrap_side_test.cpp
          stability_test.cpp
  DEPS sinew::runtime)
# Its own binary: it replaces the global operator new to count allocations.
sinew_test(NAME runtime_alloc_tests
  SOURCES alloc_test.cpp
  DEPS sinew::runtime)
if(SINEW_SUITESPARSECONFIG_LIBRARY)  # it sets SuiteSparse_config's allocators
  target_link_libraries(runtime_alloc_tests PRIVATE ${SINEW_SUITESPARSECONFIG_LIBRARY})
endif()
# Moment arms and joint torques: closed forms and exact-vs-finite-difference (runtime/arms.hpp).
sinew_test(NAME runtime_arms_tests
  SOURCES arms_test.cpp arms_fd_test.cpp arms_frame_test.cpp
  DEPS sinew::runtime Eigen3::Eigen)
# Sensitivities: closed forms and against re-solves (runtime/sensitivity.hpp).
sinew_test(NAME runtime_sensitivity_tests
  SOURCES sensitivity_test.cpp
  DEPS sinew::runtime Eigen3::Eigen)
