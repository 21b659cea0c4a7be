# apps/sinew: the `sinew` command-line driver (CLI11 only here): argument parsing, the
# sub-commands, exit codes. Everything it does is the engine's, report's and batch's.
add_executable(sinew main.cpp options.cpp run.cpp check.cpp ir_command.cpp explain.cpp
                     batch.cpp merge.cpp lsp.cpp)
sinew_layer(sinew PRIVATE apps/sinew)
# build/<preset>/bin/sinew: one place in every build tree, whatever the source layout.
set_target_properties(sinew PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(sinew PRIVATE sinew::batch sinew::report sinew::lsp sinew::engine CLI11::CLI11
                                    nlohmann_json::nlohmann_json)
sinew_warnings(sinew)
include(extensor.cmake)  # sinew compare, sinew svg (the extensor example)
