# Batch pieces that need no frontend: plan order and keys, --param parsing, sampling, the
# table's write/read round trip, the ordered thread pool.
sinew_test(NAME batch_unit_tests
  SOURCES plan_test.cpp params_test.cpp table_test.cpp pool_test.cpp
  DEPS sinew::batch)

# The run cache (each file parsed once, newton's set-up kept per shape) against the per-run
# compile: every row identical; every model's cases on a kept set-up equal to a fresh one.
sinew_test(NAME batch_cache_tests
  SOURCES cache_test.cpp setup_test.cpp
  DEPS sinew::batch)

# The sinew binary end to end: determinism across --jobs, failures kept, resume, shards + merge.
if(TARGET sinew)
  sinew_test(NAME batch_cli_tests
    SOURCES batch_cli_test.cpp
    DEPS nlohmann_json::nlohmann_json)
  target_compile_definitions(batch_cli_tests PRIVATE SINEW_BINARY="$<TARGET_FILE:sinew>")
  add_dependencies(batch_cli_tests sinew)
  # The batch against a file-size limit, a locked table, a FIFO, /dev/null; progress off a tty.
  sinew_test(NAME batch_fault_tests
    SOURCES faults_test.cpp)
  target_compile_definitions(batch_fault_tests PRIVATE SINEW_BINARY="$<TARGET_FILE:sinew>")
  add_dependencies(batch_fault_tests sinew)
endif()
