# A program outside sinew's build that uses the installed package (install_test.sh builds it
# with -DCMAKE_PREFIX_PATH=<prefix>): what docs/install.md shows a user.
cmake_minimum_required(VERSION 3.25)
project(sinew_consumer LANGUAGES CXX)

find_package(sinew 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_compile_features(consumer PRIVATE cxx_std_17)
target_link_libraries(consumer PRIVATE sinew::sinew)
