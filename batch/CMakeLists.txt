# batch: plans (specs, params, shards), the pool, the run executor, resumable outputs and
# tables, progress. The `batch` and `merge` commands themselves are the driver's (apps/sinew).
sinew_library(NAME batch
  SOURCES batch_plan.cpp batch_params.cpp batch_table.cpp batch_spec.cpp batch_output.cpp
          progress.cpp batch_run.cpp batch_planner.cpp run_cache.cpp
  DEPS sinew::report sinew::engine nlohmann_json::nlohmann_json Threads::Threads)
