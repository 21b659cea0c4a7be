// sinew: the driver. Parses the command line with CLI11 and hands over to one sub-command.
// Usage errors exit 2; everything else is the sub-command's exit code (CLI.md).
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

#include "apps/sinew/batch_command.hpp"  // batch, merge
#include "apps/sinew/commands.hpp"
#include "apps/sinew/compare_commands.hpp"

namespace {

using namespace sinew::cli;

CommonOptions render_options(int argc, char** argv);

int parse_error(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
  if (e.get_exit_code() == 0) {  // --help, --version
    app.exit(e);
    return kOk;
  }
  CommonOptions options = render_options(argc, argv);
  if (options.diagnostics_format == "json" || options.diagnostics_format == "sarif") {
    // A pipeline that asked for JSON or SARIF gets a document, not CLI11's text in its file.
    Session session;
    session.diags()
        .emit_global(sinew::support::Code::bad_option_value, e.what())
        .help("`sinew help` lists the commands and their options");
    session.render(options);
    return kUsage;
  }
  std::fprintf(stderr, "error: %s\n", e.what());
  std::fprintf(stderr, "  = help: `sinew help` lists the commands and their options\n");
  return kUsage;
}

int dispatch(int argc, char** argv) {
  CLI::App app{"sinew: compile and solve 3D tendon networks"};
  app.name("sinew");
  app.set_version_flag("--version", std::string("sinew ") + std::string(version()));
  app.require_subcommand(1, 1);
  RunArgs run;
  CheckArgs check;
  IrArgs ir;
  ExplainArgs explain;
  HelpArgs help;
  CLI::App* run_cmd = add_run(app, run);
  SweepArgs sweep;
  CLI::App* sweep_cmd = add_sweep(app, sweep);
  CLI::App* check_cmd = add_check(app, check);
  CLI::App* ir_cmd = add_ir(app, ir);
  CLI::App* explain_cmd = add_explain(app, explain);
  CLI::App* help_cmd = add_help(app, help);
  CompletionArgs completion;
  LspArgs lsp;
  CLI::App* lsp_cmd = add_lsp(app, lsp);
  FmtArgs fmt_args;
  CLI::App* fmt_cmd = add_fmt(app, fmt_args);
  StudioArgs studio;
  CLI::App* studio_cmd = add_studio(app, studio);
  BatchArgs batch;
  MergeArgs merge;
  CLI::App* batch_cmd = add_batch(app, batch);
  CLI::App* merge_cmd = add_merge(app, merge);
  CompareCommands pictures(app);                               // compare, svg
  CLI::App* completion_cmd = add_completion(app, completion);  // last: it lists the others
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return parse_error(app, e, argc, argv);
  }
  if (run_cmd->parsed()) return run_run(run);
  if (sweep_cmd->parsed()) return run_sweep(sweep);
  if (check_cmd->parsed()) return run_check(check);
  if (ir_cmd->parsed()) return run_ir(ir);
  if (explain_cmd->parsed()) return run_explain(explain);
  if (help_cmd->parsed()) return run_help(app, help);
  if (completion_cmd->parsed()) return run_completion(app, completion);
  if (lsp_cmd->parsed()) return run_lsp(lsp);
  if (fmt_cmd->parsed()) return run_fmt(fmt_args);
  if (studio_cmd->parsed()) return exec_studio(argc, argv);
  if (batch_cmd->parsed()) return run_batch(batch);
  if (merge_cmd->parsed()) return run_merge(merge);
  if (pictures.parsed()) return pictures.run();
  return kUsage;
}

// The --diagnostics-format and --color of the command line, read again from argv: the parsed
// options went with the command that threw, and a CI job reading SARIF must still get SARIF.
CommonOptions render_options(int argc, char** argv) {
  CommonOptions out;
  for (int i = 1; i < argc; ++i) {
    std::string_view arg = argv[i];
    for (auto [flag, field] :
         {std::pair{std::string_view("--diagnostics-format"), &out.diagnostics_format},
          std::pair{std::string_view("--color"), &out.color}}) {
      if (arg == flag && i + 1 < argc) *field = argv[i + 1];
      if (arg.starts_with(flag) && arg.size() > flag.size() && arg[flag.size()] == '=')
        *field = std::string(arg.substr(flag.size() + 1));
    }
  }
  return out;
}

int internal_error(int argc, char** argv, const std::string& what) {
  Session session;
  session.diags()
      .emit_global(sinew::support::Code::internal_error, "internal error: " + what)
      .note("this is a bug in sinew");
  session.render(render_options(argc, argv));
  return kErrors;
}

}  // namespace

int main(int argc, char** argv) {
  // Nothing may escape as a crash: a bug that throws still ends in a diagnostic, in the format
  // asked for, and a code. (Commands catch their own bugs first, keeping what they found.)
  try {
    return dispatch(argc, argv);
  } catch (const std::exception& e) {
    return internal_error(argc, argv, e.what());
  } catch (...) {
    return internal_error(argc, argv, "unknown exception");
  }
}
