// `sinew svg FILE [--case NAME]`: solve one case and draw the network over its bones.
#include <fmt/format.h>

#include "apps/sinew/command_frame.hpp"
#include "apps/sinew/commands.hpp"
#include "apps/sinew/compare_commands.hpp"
#include "apps/sinew/compare_run.hpp"
#include "apps/sinew/svg_picture.hpp"
#include "engine/pipeline.hpp"
#include "engine/solve_report.hpp"
#include "engine/warning_flags.hpp"
#include "report/engine_names.hpp"
#include "report/output.hpp"

namespace sinew::cli {
namespace {

// The case to draw: the named one (made from --inputs when the model lacks it), else the first.
std::optional<std::optional<ir::CaseId>> pick_case(const SvgArgs& args, ir::Model& model,
                                                   Session& session) {
  if (args.case_name.empty())
    return model.cases.empty() ? std::optional<ir::CaseId>() : ir::CaseId(0);
  std::vector<std::string> missing;
  bool synthesized = false;
  bool known = false;
  for (const auto& c : model.cases) known = known || c.name == args.case_name;
  if (!known && args.inputs.empty()) {
    session.diags().emit_global(
        support::Code::bad_option_value,
        fmt::format("`{}` has no case `{}`; give its muscle forces with --inputs", model.source,
                    args.case_name));
    return std::nullopt;
  }
  auto id = compare::case_for(model, args.case_name, args.inputs, args.side, missing, synthesized);
  for (const auto& m : missing)
    session.diags().emit_global(support::Code::compare_missing_element,
                                fmt::format("--inputs names `{}`, which the model lacks", m));
  if (!id || !missing.empty()) return std::nullopt;
  return std::optional<ir::CaseId>(*id);
}

}  // namespace

CLI::App* add_svg(CLI::App& app, SvgArgs& args) {
  CLI::App* sub = app.add_subcommand("svg", "solve one case and draw the network as SVG");
  sub->add_option("FILE", args.file, "the model (.sinew)")->required();
  sub->add_option("--case", args.case_name, "the case to draw (default: the first)");
  sub->add_option("--inputs", args.inputs,
                  "muscle forces for a case the model lacks, e.g. \"EC=25 DI=25 PI=25\" (N)");
  sub->add_option("--side", args.side, "side spelling used to find --inputs muscles (radial)");
  sub->add_option("--solver", args.solver, "newton (default) or relax")
      ->check(CLI::IsMember({"newton", "relax"}));
  sub->add_option("--title", args.title, "the picture's title");
  sub->add_option("-o,--output", args.output, "write here instead of stdout");
  add_common_options(*sub, args.common);
  return sub;
}

int run_svg(const SvgArgs& args) {
  return on_compiled_model(
      args.common, args.file, [&](ir::Model& model, const auto&, Session& session) {
        const auto which = pick_case(args, model, session);
        if (!which) return kOk;  // (reported)
        runtime::SolverOptions solver = solver_options(args.common, args.solver);
        runtime::CaseResult result = solve_and_report(model, *which, solver, session.diags());
        std::string title = args.title.empty()
                                ? fmt::format("{} - case {}", model.source, result.name)
                                : args.title;
        if (!write_output(svg::render_network(model, result, title), args.output, session))
          return kUsage;
        return result.report.converged() ? kOk : kNotConverged;
      });
}

}  // namespace sinew::cli
