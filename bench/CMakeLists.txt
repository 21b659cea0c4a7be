# Benchmarks (Google Benchmark). Built in CI (warning-free), run by bench/report, never in CI.
add_library(sinew_bench_support STATIC models.cpp)
target_link_libraries(sinew_bench_support PUBLIC sinew::engine sinew::frontend sinew::runtime sinew::ir
                                                 sinew::support fmt::fmt)
target_compile_definitions(sinew_bench_support PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(sinew_bench_support PUBLIC ${PROJECT_SOURCE_DIR})  # bench/*.hpp
sinew_warnings(sinew_bench_support)

# heap_meter.cpp replaces the global operator new: it goes into each executable, not a library.
function(sinew_bench name)
  add_executable(${name} ${ARGN} heap_meter.cpp)
  target_link_libraries(${name} PRIVATE sinew_bench_support benchmark::benchmark)
  if(SINEW_SUITESPARSECONFIG_LIBRARY)  # heap_meter sets SuiteSparse_config's allocators
    target_link_libraries(${name} PRIVATE ${SINEW_SUITESPARSECONFIG_LIBRARY})
  endif()
  sinew_warnings(${name})
endfunction()

sinew_bench(bench_solve solve_bench.cpp)
sinew_bench(bench_compile compile_bench.cpp)

# The general-purpose baseline: Debian's Ceres 2.1 (libceres-dev), bench-only and optional.
find_package(Ceres 2 QUIET)
if(Ceres_FOUND)
  sinew_bench(bench_ceres ceres_bench.cpp)
  target_link_libraries(bench_ceres PRIVATE Ceres::ceres)
else()
  message(STATUS "Ceres not found: bench_ceres is not built (apt-get install libceres-dev)")
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/batch/CMakeLists.txt)
  add_subdirectory(batch)
endif()

# newton's success rate and time on the extensor sweep, beside relax's (issue 12).
sinew_bench(bench_sweep sweep_bench.cpp)
target_compile_definitions(bench_sweep PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The lint passes on a 1e5-strand star and a 1e5-node chain (issue 14: n log n at most).
sinew_bench(bench_lint lint_bench.cpp)
target_link_libraries(bench_lint PRIVATE sinew::lint)

# The public API's kept Solver against a solve and a compile per change (issue 20).
if(TARGET sinew_api)
  add_executable(bench_api api_bench.cpp)
  target_link_libraries(bench_api PRIVATE sinew::sinew benchmark::benchmark)
  target_compile_definitions(bench_api PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  sinew_warnings(bench_api)
endif()

# Every sensitivity of the extensor model against a plain solve (issue 18 item 4).
sinew_bench(bench_sensitivity sensitivity_bench.cpp)
target_link_libraries(bench_sensitivity PRIVATE sinew::engine)
target_compile_definitions(bench_sensitivity PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
