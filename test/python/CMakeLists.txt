# The Python module's pytest files, one CTest each (python_<file>), run by Debian's python3
# with PYTHONPATH at the build tree's module (build/<preset>/python).
#
# Not under sanitizers (the asan preset): a sanitized extension cannot load into an
# unsanitized python3 without LD_PRELOAD of the sanitizer runtimes, which makes python3's own
# allocations fail the leak check. The module is still built there.
if(NOT TARGET sinew_python)
  return()
endif()
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "test/python: skipped under sanitizers (see docs/python.md)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, pytest"
                RESULT_VARIABLE sinew_python_test_deps OUTPUT_QUIET ERROR_QUIET)
if(NOT sinew_python_test_deps EQUAL 0)
  message(WARNING "test/python: ${Python3_EXECUTABLE} lacks numpy or pytest "
                  "(apt-get install python3-numpy python3-pytest); the Python tests are not run")
  return()
endif()

file(GLOB sinew_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${sinew_python_tests})
  get_filename_component(name ${file} NAME_WE)
  string(REGEX REPLACE "^test_" "python_" name ${name})
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
    "PYTHONPATH=$<TARGET_FILE_DIR:sinew_python>/..;PYTHONDONTWRITEBYTECODE=1;SINEW_SOURCE_DIR=${PROJECT_SOURCE_DIR};SINEW_BUILD_DIR=${PROJECT_BINARY_DIR};SINEW_CMAKE=${CMAKE_COMMAND}")
endforeach()
