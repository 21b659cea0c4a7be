# cli: the sinew driver.
# sinew_cli holds the parts that need no frontend or runtime code (result rendering, -W parsing,
# atomic output, solver diagnostics), so they are unit-tested on hand-built IR and results.
sinew_library(NAME cli
  SOURCES results.cpp joints.cpp output.cpp
  DEPS sinew::engine sinew::runtime sinew::ir sinew::support)
# batch/merge pieces that need no frontend or runtime: plan, params, table, spec, output, progress.
sinew_library(NAME cli_batch
  SOURCES batch_plan.cpp batch_params.cpp batch_table.cpp batch_spec.cpp batch_output.cpp progress.cpp
  DEPS sinew::cli nlohmann_json::nlohmann_json Threads::Threads)

# The executable needs every layer; it is built once the frontend and runtime targets exist.
if(TARGET sinew_frontend AND TARGET sinew_runtime)
  add_executable(sinew main.cpp options.cpp run.cpp check.cpp ir_command.cpp explain.cpp
                       batch.cpp batch_run.cpp batch_planner.cpp merge.cpp)
  target_link_libraries(sinew PRIVATE sinew::cli_batch sinew::cli sinew::frontend sinew::runtime sinew::lint
                                      sinew::ir sinew::support CLI11::CLI11)
  sinew_warnings(sinew)
  target_link_libraries(sinew PRIVATE sinew::engine nlohmann_json::nlohmann_json)
endif()
include(extensor.cmake)  # sinew compare, sinew svg (the extensor example)
