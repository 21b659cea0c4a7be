# The C++ synthesis example (docs/api.md), built against the public API as a user would.
if(TARGET sinew_api)
  add_executable(synthesis synthesis.cpp)
  target_link_libraries(synthesis PRIVATE sinew::sinew)
  sinew_warnings(synthesis)
  if(SINEW_BUILD_TESTS)
    add_test(NAME example_synthesis_cpp COMMAND synthesis)
    # Every candidate solved, and the network that produced the target table ranked first.
    set_tests_properties(example_synthesis_cpp PROPERTIES PASS_REGULAR_EXPRESSION
                         "0 not solved[^\n]*\n[^\n]*\n[^\n]*\n   1  JC\\+JU\\+JK\\+KR ")
  endif()
endif()
