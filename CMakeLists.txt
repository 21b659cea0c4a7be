cmake_minimum_required(VERSION 3.25)
project(sinew VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every library may end up in libsinew.so or the Python module: position-independent, and
# nothing visible beyond what include/sinew/ marks SINEW_API.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
include(GNUInstallDirs)

option(SINEW_WERROR "Treat warnings as errors" OFF)
option(SINEW_BUILD_TESTS "Build the test suite" ON)
option(SINEW_BUILD_BENCH "Build the benchmarks" ON)
option(SINEW_FUZZ "Build libFuzzer targets (clang only)" OFF)

find_package(fmt 9 REQUIRED)
find_package(pegtl 3.2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

include(cmake/SinewTarget.cmake)

# One folder, one library; the link lines below each folder state the architecture's arrows.
add_subdirectory(support)
add_subdirectory(grammar)
add_subdirectory(ir)
add_subdirectory(frontend)
add_subdirectory(runtime)
add_subdirectory(engine)
add_subdirectory(cli)

if(SINEW_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  add_subdirectory(test)
endif()
add_subdirectory(examples/synthesis)  # the API's synthesis example (and its test)
if(SINEW_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()
