# The installed package (cmake/SinewInstall.cmake, docs/install.md): install_test.sh installs
# this build into a temporary prefix, moves it, builds and runs consumer/ against it and runs the
# moved `sinew`. It needs the whole build (cmake --install copies every installed target).
if(NOT TARGET sinew OR NOT TARGET sinew_api)
  return()
endif()
add_test(NAME install_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_COMMAND} ${CMAKE_GENERATOR}
                 ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties(install_package PROPERTIES LABELS install TIMEOUT 180)
# Under the sanitizers libsinew.so needs the ASan/UBSan runtime, which a plain consumer does not
# link: the test is registered but disabled there (ctest lists it as "Disabled").
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set_tests_properties(install_package PROPERTIES DISABLED TRUE)
endif()
