// The options of `sinew studio`, parsed by `sinew` (for --help, completions and the man page)
// and again by `sinew-studio`, which serves (studio.cpp, studio_main.cpp).
#include "apps/sinew/commands.hpp"

namespace sinew::cli {

CLI::App* add_studio(CLI::App& app, StudioArgs& args) {
  CLI::App* sub = app.add_subcommand("studio", "the studio: edit, check and solve in a browser");
  sub->add_option("FILE", args.files, "the models it may read and write (.sinew)");
  sub->add_option("--port", args.port, "listen on this port of 127.0.0.1 (0: any free one)")
      ->check(CLI::Range(0, 65535));
  sub->add_flag("--no-open", args.no_open, "do not open a browser; just print the URL");
  return sub;
}

}  // namespace sinew::cli
