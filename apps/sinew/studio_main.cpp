// `sinew-studio`: the studio's local server, started by `sinew studio` (studio_exec.cpp) as
// `sinew-studio studio [FILE ...] [--port N] [--no-open]`; the same options, parsed again.
#include <CLI/CLI.hpp>

#include "apps/sinew/commands.hpp"

int main(int argc, char** argv) {
  using namespace sinew::cli;
  CLI::App app("sinew-studio: the studio's local server (run it as `sinew studio`)",
               "sinew-studio");
  StudioArgs args;
  add_studio(app, args);
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return run_studio(args);
}
