// `sinew ir FILE`: print the verified IR as text (stable, diffable) or JSON.
#include "apps/sinew/commands.hpp"
#include "engine/pipeline.hpp"
#include "frontend/compile.hpp"
#include "ir/json.hpp"
#include "ir/print.hpp"
#include "ir/verify.hpp"
#include "report/engine_names.hpp"
#include "report/output.hpp"

namespace sinew::cli {

CLI::App* add_ir(CLI::App& app, IrArgs& args) {
  CLI::App* sub = app.add_subcommand("ir", "print the verified IR");
  sub->add_option("FILE", args.file, "the model (.sinew)")->required();
  sub->add_option("--format", args.format, "text (default) or json")
      ->check(CLI::IsMember({"text", "json"}));
  sub->add_flag("--locations", args.locations, "text: add each entity's source location");
  add_common_options(*sub, args.common);
  return sub;
}

int run_ir(const IrArgs& args) {
  Session session;
  if (auto options = command_options(args.common, session)) {
    size_t errors_before = session.diags().error_count();
    auto model = frontend::compile_file(args.file, session.sources(), session.diags(), *options);
    // A model that fails verification is still printed: the dump is what a bug report needs.
    if (model && session.diags().error_count() == errors_before) {
      ir::verify(*model, session.diags());
      std::string text = args.format == "json"
                             ? ir::to_json(*model, &session.sources())
                             : ir::print(*model, args.locations, &session.sources());
      write_output(text, "", session);
    }
  }
  session.render(args.common);
  return session.exit_code();
}

}  // namespace sinew::cli
