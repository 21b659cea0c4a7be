// The sub-commands of `sinew`, one .cpp each. Each `add_*` registers its CLI11 sub-command and
// the options it fills; each `run_*` does the work and returns the exit code (session.hpp).
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "engine/session.hpp"
#include "report/engine_names.hpp"

namespace sinew::cli {

/// Adds the options every compiling command takes (--color, --diagnostics-format, --set,
/// --variant, --threshold, --under-relaxation, --max-iterations).
void add_common_options(CLI::App& sub, CommonOptions& options);

struct RunArgs {
  CommonOptions common;
  std::string file;
  std::vector<std::string> cases;
  std::string solver = "newton";
  std::string format = "table";
  std::string csv_table = "elements";  ///< --csv-table: which tidy CSV table
  std::string output;
  bool sensitivities = false;  ///< --sensitivities: derivatives at each equilibrium
};
CLI::App* add_run(CLI::App& app, RunArgs& args);
int run_run(const RunArgs& args);

struct SweepArgs {
  CommonOptions common;
  std::string file;
  std::string joint;      ///< NAME=FROM..TO:STEP, deg
  std::string case_name;  ///< empty: the first case
  std::string format = "table";
  std::string output;
  bool solve = false;  ///< solve the case again at every angle (tensions per posture)
};
CLI::App* add_sweep(CLI::App& app, SweepArgs& args);
int run_sweep(const SweepArgs& args);

struct CheckArgs {
  CommonOptions common;
  std::vector<std::string> files;
};
CLI::App* add_check(CLI::App& app, CheckArgs& args);
int run_check(const CheckArgs& args);

struct IrArgs {
  CommonOptions common;
  std::string file;
  std::string format = "text";
  bool locations = false;
};
CLI::App* add_ir(CLI::App& app, IrArgs& args);
int run_ir(const IrArgs& args);

struct ExplainArgs {
  std::string code;
  std::string color = "auto";
};
CLI::App* add_explain(CLI::App& app, ExplainArgs& args);
int run_explain(const ExplainArgs& args);

struct HelpArgs {
  std::string command;
};
CLI::App* add_help(CLI::App& app, HelpArgs& args);
int run_help(const CLI::App& app, const HelpArgs& args);

struct CompletionArgs {
  std::string shell;   ///< bash | zsh | fish | man
  std::string output;  ///< -o: a file instead of stdout
};
CLI::App* add_completion(CLI::App& app, CompletionArgs& args);
int run_completion(const CLI::App& app, const CompletionArgs& args);

struct FmtArgs {
  std::vector<std::string> files;
  bool check = false;
  CommonOptions common;  ///< --color and --diagnostics-format only
};
CLI::App* add_fmt(CLI::App& app, FmtArgs& args);
int run_fmt(const FmtArgs& args);

struct LspArgs {
  bool stdio = true;
};
CLI::App* add_lsp(CLI::App& app, LspArgs& args);
int run_lsp(const LspArgs& args);

struct StudioArgs {
  std::vector<std::string> files;
  int port = 8470;  ///< the default port of 127.0.0.1
  bool no_open = false;
};
CLI::App* add_studio(CLI::App& app, StudioArgs& args);
int run_studio(const StudioArgs& args);  ///< in sinew-studio only (studio.cpp)
/// `sinew studio`: replaces this process by `sinew-studio` beside it, with the arguments after
/// `studio`; returns only when that cannot start (a diagnostic, kUsage).
int exec_studio(int argc, char** argv);

}  // namespace sinew::cli
