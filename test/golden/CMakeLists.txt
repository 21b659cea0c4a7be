# Golden tests: ONE CTest test per test/golden/**/*.sinew, named golden/<path>. Each runs the
# sinew binary from the project root with the relative path and compares its output byte for
# byte with the sidecars (run_golden.cmake says which). `SINEW_BLESS=1 ctest -R golden`
# rewrites the sidecars instead; review the diff like code.
if(NOT TARGET sinew)
  return()
endif()

file(GLOB_RECURSE sinew_golden_files CONFIGURE_DEPENDS
     RELATIVE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*.sinew)
list(SORT sinew_golden_files)
foreach(file IN LISTS sinew_golden_files)
  string(REGEX REPLACE "^test/golden/" "" name "${file}")
  add_test(NAME golden/${name}
           COMMAND ${CMAKE_COMMAND} -DSINEW=$<TARGET_FILE:sinew> -DFILE=${file}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
