# ARCHITECTURE.md's dependency arrows, checked on the #include lines (the link lines check the rest).
add_test(NAME layering_includes
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)

# The include paths carry the arrows too: with the runtime's layers only, the frontend's
# headers are not found (and the runtime's own dependencies are).
set(runtime_layers -I${PROJECT_BINARY_DIR}/layers/runtime -I${PROJECT_BINARY_DIR}/layers/ir
                   -I${PROJECT_BINARY_DIR}/layers/support)
add_test(NAME layering_forbidden_include_fails
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only ${runtime_layers}
          ${CMAKE_CURRENT_SOURCE_DIR}/forbidden_include.cpp)
set_tests_properties(layering_forbidden_include_fails PROPERTIES PASS_REGULAR_EXPRESSION
                     "frontend/compile.hpp: No such file")
add_test(NAME layering_allowed_include_compiles
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only ${runtime_layers}
          ${CMAKE_CURRENT_SOURCE_DIR}/allowed_include.cpp)
