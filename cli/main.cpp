// sinew: the driver. Parses the command line with CLI11 and hands over to one sub-command.
// Usage errors exit 2; everything else is the sub-command's exit code (CLI.md).
#include <cstdio>
#include <exception>

#include "cli/batch_command.hpp"  // batch, merge
#include "cli/commands.hpp"
#include "cli/extensor_commands.hpp"

namespace {

using namespace sinew::cli;

int parse_error(const CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == 0) {  // --help, --version
    app.exit(e);
    return kOk;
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
  CLI::App* check_cmd = add_check(app, check);
  CLI::App* ir_cmd = add_ir(app, ir);
  CLI::App* explain_cmd = add_explain(app, explain);
  CLI::App* help_cmd = add_help(app, help);
  BatchArgs batch;
  MergeArgs merge;
  CLI::App* batch_cmd = add_batch(app, batch);
  CLI::App* merge_cmd = add_merge(app, merge);
  ExtensorCommands extensor(app);  // compare, svg
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return parse_error(app, e);
  }
  if (run_cmd->parsed()) return run_run(run);
  if (check_cmd->parsed()) return run_check(check);
  if (ir_cmd->parsed()) return run_ir(ir);
  if (explain_cmd->parsed()) return run_explain(explain);
  if (help_cmd->parsed()) return run_help(app, help);
  if (batch_cmd->parsed()) return run_batch(batch);
  if (merge_cmd->parsed()) return run_merge(merge);
  if (extensor.parsed()) return extensor.run();
  return kUsage;
}

}  // namespace

int main(int argc, char** argv) {
  // Nothing may escape as a crash: a bug that throws still ends in a message and a code.
  try {
    return dispatch(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error[E0009]: internal error: %s\n  = note: this is a bug in sinew\n",
                 e.what());
  } catch (...) {
    std::fprintf(stderr, "error[E0009]: internal error: unknown exception\n");
  }
  return kErrors;
}
