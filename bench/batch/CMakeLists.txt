# Batch throughput: runs per second on the extensor models (else the legacy ones), 1 and 2
# threads, in one process. Compiles the run executor with the driver's pipeline directly.
if(TARGET sinew_batch)
  add_executable(bench_batch batch_bench.cpp)
  target_link_libraries(bench_batch PRIVATE sinew::batch sinew::report sinew::engine sinew::frontend
                        sinew::runtime sinew::ir sinew::support benchmark::benchmark)
  target_compile_definitions(bench_batch PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(bench_batch PRIVATE ${PROJECT_SOURCE_DIR})
  sinew_warnings(bench_batch)
endif()
