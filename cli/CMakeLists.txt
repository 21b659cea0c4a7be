# cli: the sinew driver.
# sinew_cli holds the parts that need no frontend or runtime code (result rendering, -W parsing,
# atomic output, solver diagnostics), so they are unit-tested on hand-built IR and results.
sinew_library(NAME cli
  SOURCES session.cpp warning_flags.cpp results.cpp joints.cpp output.cpp solve_report.cpp
          surface_report.cpp
  DEPS sinew::ir sinew::support)
target_compile_definitions(sinew_cli PRIVATE SINEW_VERSION="${PROJECT_VERSION}")
# batch/merge pieces that need no frontend or runtime: plan, params, table, spec, output, progress.
sinew_library(NAME cli_batch
  SOURCES batch_plan.cpp batch_params.cpp batch_table.cpp batch_spec.cpp batch_output.cpp progress.cpp
  DEPS sinew::cli nlohmann_json::nlohmann_json Threads::Threads)

# The executable needs every layer; it is built once the frontend and runtime targets exist.
if(TARGET sinew_frontend AND TARGET sinew_runtime)
  add_executable(sinew main.cpp options.cpp pipeline.cpp run.cpp check.cpp ir_command.cpp explain.cpp
                       batch.cpp batch_run.cpp batch_planner.cpp merge.cpp)
  target_link_libraries(sinew PRIVATE sinew::cli_batch sinew::cli sinew::frontend sinew::runtime sinew::lint
                                      sinew::ir sinew::support CLI11::CLI11)
  sinew_warnings(sinew)
  # The project lint config (.sinew-lint.json) read by `sinew check`; owned by the lint engineer.
  target_sources(sinew PRIVATE lint_config.cpp)
  target_link_libraries(sinew PRIVATE nlohmann_json::nlohmann_json)
endif()
include(extensor.cmake)  # sinew compare, sinew svg (the extensor example)
