sinew_test(NAME support_tests
  SOURCES source_test.cpp diagnostics_test.cpp render_test.cpp json_depth_test.cpp
  DEPS sinew::support)

# Every code: a registry line, an explain page, a source that emits it, a golden or test.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME code_registry
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/code_registry_test.py
                   ${PROJECT_SOURCE_DIR})
endif()
