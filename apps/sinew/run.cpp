// `sinew run FILE`: compile, verify, solve every case (or the named ones), print the results.
#include <fmt/format.h>

#include <algorithm>

#include "apps/sinew/command_frame.hpp"
#include "apps/sinew/commands.hpp"
#include "engine/pipeline.hpp"
#include "engine/sensitivity_params.hpp"
#include "engine/warning_flags.hpp"
#include "report/csv_tables.hpp"
#include "report/engine_names.hpp"
#include "report/output.hpp"
#include "report/results.hpp"

namespace sinew::cli {
namespace {

std::vector<std::string> case_names(const ir::Model& m) {
  std::vector<std::string> names;
  for (const auto& c : m.cases) names.push_back(c.name);
  if (names.empty()) names.emplace_back("default");
  return names;
}

// The cases to solve: every one (nullopt = the model's default case when it has none), or
// those named by --case. An unknown name is reported at its option text.
std::optional<std::vector<std::optional<ir::CaseId>>> select_cases(const ir::Model& m,
                                                                   const RunArgs& args,
                                                                   Session& session) {
  std::vector<std::optional<ir::CaseId>> out;
  if (args.cases.empty()) {
    for (size_t i = 0; i < m.cases.size(); ++i)
      out.emplace_back(ir::CaseId(static_cast<int32_t>(i)));
    if (m.cases.empty()) out.emplace_back(std::nullopt);
    return out;
  }
  bool ok = true;
  for (const auto& name : args.cases) {
    auto it =
        std::find_if(m.cases.begin(), m.cases.end(), [&](const auto& c) { return c.name == name; });
    if (it != m.cases.end()) {
      out.emplace_back(ir::CaseId(static_cast<int32_t>(it - m.cases.begin())));
    } else if (m.cases.empty() && name == "default") {
      out.emplace_back(std::nullopt);
    } else {
      ok = false;
      support::Span span = session.add_command_line("--case " + name);
      span.begin = 7;
      auto d = session.diags().emit(support::Code::bad_option_value, span,
                                    fmt::format("`{}` has no case `{}`", m.source, name),
                                    "no such case");
      if (auto guess = support::closest_name(name, case_names(m)))
        d.help(fmt::format("did you mean `{}`?", *guess));
      else
        d.note(fmt::format("its cases are: {}", fmt::join(case_names(m), ", ")));
    }
  }
  if (!ok) return std::nullopt;
  return out;
}

std::string render(const RunArgs& args, const ir::Model& m,
                   const std::vector<runtime::CaseResult>& results) {
  if (args.format == "json") return render_json(m, results);
  if (args.format == "csv") return render_csv_table(m, results, args.csv_table);
  return render_table(m, results);
}

// --sensitivities needs newton's equilibrium: relax's holds only to its threshold.
bool sensitivities_usable(const RunArgs& args, Session& session) {
  if (!args.sensitivities || args.solver != "relax") return true;
  support::Span span = session.add_command_line("--sensitivities --solver relax");
  span.end = span.begin + 15;
  session.diags()
      .emit(support::Code::bad_option_value, span,
            "--sensitivities needs newton's equilibrium; relax stops at its threshold",
            "not with --solver relax")
      .help("drop `--solver relax` (newton is the default)");
  return false;
}

int solve_and_print(const RunArgs& args, const ir::Model& model,
                    const frontend::CompileOptions& compile, Session& session) {
  auto selected = select_cases(model, args, session);
  if (!selected) return session.exit_code();
  runtime::SolverOptions options = solver_options(args.common, args.solver);
  std::vector<runtime::CaseResult> results;
  bool all_solved = true;
  for (const auto& which : *selected) {
    results.push_back(solve_and_report(model, which, options, session.diags()));
    all_solved = all_solved && results.back().report.converged();
    if (args.sensitivities)
      results.back().sensitivities = case_sensitivities(
          model, which, results.back(), file_recompiler(args.file, compile, session));
  }
  if (!write_output(render(args, model, results), args.output, session)) return kUsage;
  return all_solved ? kOk : kNotConverged;
}

}  // namespace

CLI::App* add_run(CLI::App& app, RunArgs& args) {
  CLI::App* sub =
      app.add_subcommand("run", "compile, solve every case (or the named ones), print results");
  sub->add_option("FILE", args.file, "the model (.sinew)")->required();
  sub->add_option("--case", args.cases, "solve only this case (repeatable)");
  sub->add_option("--solver", args.solver, "newton (default) or relax")
      ->check(CLI::IsMember({"newton", "relax"}));
  sub->add_option("--format", args.format, "table (default), csv or json")
      ->check(CLI::IsMember({"table", "csv", "json"}));
  sub->add_option("--csv-table", args.csv_table,
                  "with --format csv: elements (default), nodes, joints, moment_arms, "
                  "joint_torques or wraps (one tidy table, docs/cli.md)")
      ->check(CLI::IsMember(csv_table_names()));
  sub->add_option("-o,--output", args.output,
                  "write results here (whole or not at all) instead of stdout");
  sub->add_flag("--sensitivities", args.sensitivities,
                "also the derivative of every tension, position and reaction with respect to "
                "every param, muscle force, modulus and load, with elasticities (docs/cli.md)");
  add_common_options(*sub, args.common);
  return sub;
}

int run_run(const RunArgs& args) {
  Session session;
  int code = kOk;
  if (auto options = command_options(args.common, session)) {
    if (!sensitivities_usable(args, session)) {
      code = kUsage;
    } else if (auto model = compile_and_verify(args.file, *options, session)) {
      code = solve_and_print(args, *model, *options, session);
    }
  }
  return finish(session, args.common, code);
}

}  // namespace sinew::cli
