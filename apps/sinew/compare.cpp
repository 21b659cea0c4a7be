// `sinew compare`: compile Model 1 and Model 2 (two variants of one file, or two files), solve
// both in every case of the reference table, print the table (or its chart) and the findings
// given with --findings; with --samples, repeat over perturbed params and report how often
// each finding holds. No study is known here: the table, the variants and the findings are
// the user's (studies/extensor/ holds the founding paper's).
#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "apps/sinew/command_frame.hpp"
#include "apps/sinew/commands.hpp"
#include "apps/sinew/compare_commands.hpp"
#include "apps/sinew/compare_findings.hpp"
#include "apps/sinew/compare_run.hpp"
#include "apps/sinew/svg_picture.hpp"
#include "engine/pipeline.hpp"
#include "engine/solve_report.hpp"
#include "engine/warning_flags.hpp"
#include "report/engine_names.hpp"
#include "report/output.hpp"

namespace sinew::cli {
namespace {

using compare::ReferenceRow;

// A mirrored pair whose tensions differ by more than this (N, twice relax's 0.25 N residual
// threshold) is noted: the equilibrium found is not symmetric.
constexpr double kAsymmetryNote_N = 0.5;

std::optional<std::vector<ReferenceRow>> load_reference(const std::string& path, Session& session) {
  support::LoadError error = support::LoadError::none;
  support::FileId id = session.sources().load(path, &error);
  if (error != support::LoadError::none) {
    session.diags().emit_global(support::Code::file_not_found,
                                fmt::format("cannot read the reference table `{}`", path));
    return std::nullopt;
  }
  const support::SourceFile& file = session.sources().file(id);
  compare::ReferenceError bad;
  auto rows = compare::parse_reference(file.text(), bad);
  if (!rows) {
    uint32_t line = static_cast<uint32_t>(std::max(1, bad.line));
    uint32_t begin = line <= file.line_count()
                         ? static_cast<uint32_t>(file.line_text(line).data() - file.text().data())
                         : 0;
    uint32_t size =
        line <= file.line_count() ? static_cast<uint32_t>(file.line_text(line).size()) : 0;
    session.diags()
        .emit(support::Code::bad_reference, support::Span{id, begin, begin + size}, bad.message,
              "here")
        .note("columns: case,inputs,element,model1_N,model2_N,pct_change; `#` lines are comments");
  }
  return rows;
}

// The span of `length` bytes at `offset` of a loaded file (clamped to it).
support::Span span_at(const support::SourceFile& file, support::FileId id, size_t offset,
                      size_t length) {
  auto size = static_cast<uint32_t>(file.text().size());
  auto begin = static_cast<uint32_t>(std::min<size_t>(offset, size));
  return support::Span{id, begin, static_cast<uint32_t>(std::min<size_t>(begin + length, size))};
}

std::optional<std::vector<compare::Finding>> load_findings(const std::string& path,
                                                           const std::vector<ReferenceRow>& ref,
                                                           Session& session) {
  support::LoadError error = support::LoadError::none;
  support::FileId id = session.sources().load(path, &error);
  if (error != support::LoadError::none) {
    session.diags().emit_global(support::Code::file_not_found,
                                fmt::format("cannot read the findings file `{}`", path));
    return std::nullopt;
  }
  const support::SourceFile& file = session.sources().file(id);
  compare::FindingsError bad;
  auto findings = compare::parse_findings(file.text(), bad);
  std::optional<compare::FindingsError> names;
  if (findings) names = compare::check_names(*findings, ref, file.text());
  if (findings && !names) return findings;
  const compare::FindingsError& e = findings ? *names : bad;
  auto note =
      "a finding: {\"id\": ..., \"text\": ..., \"holds\": \"T2(I, AC/BC) >= 2 * "
      "T1(I, AC/BC)\"}; the expressions are in docs/cli.md (Findings)";
  if (e.length == 0)
    session.diags()
        .emit_global(support::Code::bad_findings, fmt::format("`{}`: {}", path, e.message))
        .note(note);
  else
    session.diags()
        .emit(support::Code::bad_findings, span_at(file, id, e.offset, e.length), e.message, "here")
        .note(note);
  return std::nullopt;
}

struct Which {
  std::vector<std::string> variants, sets;
};

// Model k's compile options: the common ones plus its own variants and params.
std::optional<frontend::CompileOptions> options_for(const CompareArgs& args, const Which& which,
                                                    const std::vector<std::string>& extra_sets,
                                                    Session& session) {
  CommonOptions common = args.common;
  common.variants.insert(common.variants.end(), which.variants.begin(), which.variants.end());
  common.sets.insert(common.sets.end(), which.sets.begin(), which.sets.end());
  common.sets.insert(common.sets.end(), extra_sets.begin(), extra_sets.end());
  return compile_options(common, session);
}

std::array<Which, 2> models_of(const CompareArgs& args) {
  return {Which{args.model1, args.model1_sets}, Which{args.model2, args.model2_sets}};
}

// Compiles and solves both models; nullopt when either failed to compile.
std::optional<std::array<compare::ModelRun, 2>> solve_both(
    const CompareArgs& args, const std::vector<ReferenceRow>& ref,
    const std::vector<std::string>& extra_sets, Session& session, bool report) {
  auto which = models_of(args);
  runtime::SolverOptions solver = solver_options(args.common, args.solver);
  std::array<std::optional<ir::Model>, 2> models;
  for (size_t k = 0; k < 2; ++k) {  // both compiled before any solver error is reported
    const std::string& file = args.files[std::min(k, args.files.size() - 1)];
    auto options = options_for(args, which[k], extra_sets, session);
    if (!options) return std::nullopt;
    models[k] = compile_and_verify(file, *options, session);
    if (!models[k]) return std::nullopt;
  }
  std::array<compare::ModelRun, 2> runs;
  for (size_t k = 0; k < 2; ++k)
    runs[k] = compare::solve_reference_cases(std::move(*models[k]), ref, solver, args.side);
  for (size_t k = 0; k < 2 && report; ++k)
    for (const auto& r : runs[k].results) report_result(runs[k].model, r, solver, session.diags());
  return runs;
}

void report_missing(const compare::ModelRun& run, int k, Session& session) {
  for (const auto& name : run.missing)
    session.diags()
        .emit_global(support::Code::compare_missing_element,
                     fmt::format("model {} (`{}`) has no `{}` for the reference table", k,
                                 run.model.source, name))
        .note(fmt::format("looked for `{0}`, `{1}.{0}`, `{0}.{1}`, `{0}_{1}` and `{0}[{1}]`", name,
                          run.side));
}

std::string label(const compare::ModelRun& run, const Which& w) {
  std::string s = run.model.source;
  for (const auto& v : w.variants) s += " " + v;
  for (const auto& v : w.sets) s += " " + v;
  return s;
}

// The chart's title names the solver and how many params --set changes in both models.
std::string chart_title(const CompareArgs& args) {
  size_t n = args.common.sets.size();
  return fmt::format("Tensions at equilibrium ({}{}): sinew against the paper", args.solver,
                     n == 0 ? "" : fmt::format(", {} param{} --set", n, n == 1 ? "" : "s"));
}

int print_table(const CompareArgs& args, const std::vector<ReferenceRow>& ref,
                const std::vector<compare::Finding>& findings, Session& session) {
  auto runs = solve_both(args, ref, {}, session, true);
  if (!runs) return kErrors;
  compare::Table table = compare::compare_runs(ref, (*runs)[0], (*runs)[1]);
  compare::add_findings(table, findings);
  auto which = models_of(args);
  table.model1_label = label((*runs)[0], which[0]);
  table.model2_label = label((*runs)[1], which[1]);
  report_missing((*runs)[0], 1, session);
  report_missing((*runs)[1], 2, session);
  for (int k = 0; k < 2; ++k)
    for (const auto& a : compare::asymmetries((*runs)[k]))
      if (a.difference > kAsymmetryNote_N)
        std::fprintf(stderr,
                     "note: model %d, case %s: `%s` and its mirror image `%s` differ by %.2f N "
                     "(the table reports one side)\n",
                     k + 1, a.case_name.c_str(), a.element.c_str(), a.image.c_str(), a.difference);
  if ((*runs)[0].synthesized_cases || (*runs)[1].synthesized_cases)
    std::fprintf(stderr,
                 "note: cases the model does not define were made from the reference's "
                 "`inputs` column (muscle forces in N)\n");
  std::string text = args.format == "json"  ? compare::render_json(table)
                     : args.format == "csv" ? compare::render_csv(table)
                     : args.format == "svg" ? svg::render_chart(table, chart_title(args))
                                            : compare::render_table(table);
  if (!write_output(text, args.output, session)) return kUsage;
  bool solved = (*runs)[0].all_converged() && (*runs)[1].all_converged();
  return solved ? kOk : kNotConverged;
}

}  // namespace

std::optional<std::array<compare::ModelRun, 2>> solve_both_for_robustness(
    const CompareArgs& args, const std::vector<ReferenceRow>& ref,
    const std::vector<std::string>& extra_sets, Session& session) {
  return solve_both(args, ref, extra_sets, session, false);
}

int run_robustness(const CompareArgs& args, const std::vector<ReferenceRow>& ref,
                   const std::vector<compare::Finding>& findings, Session& session);

// One file compares two of its variants (or param sets): they must be named.
bool models_named(const CompareArgs& args, Session& session) {
  bool none = args.model1.empty() && args.model2.empty() && args.model1_sets.empty() &&
              args.model2_sets.empty();
  if (args.files.size() == 2 || !none) return true;
  session.diags()
      .emit_global(support::Code::bad_option_value,
                   "one model file: name the two models it holds with --model1 and --model2")
      .note(
          "e.g. `--model1 topology=winslow --model2 topology=garcia_elias` (variants) or "
          "--model1-set / --model2-set NAME=VALUE (params); or give two model files");
  return false;
}

int run_compare(const CompareArgs& args) {
  Session session;
  int code = kOk;
  auto policy = parse_warning_flags(args.common.warning_flags, session);
  auto ref = load_reference(args.reference, session);
  std::optional<std::vector<compare::Finding>> findings = std::vector<compare::Finding>{};
  if (ref && !args.findings.empty()) findings = load_findings(args.findings, *ref, session);
  if (policy && ref && findings && models_named(args, session)) {
    session.diags().set_policy(*policy);
    code = args.samples > 0 ? run_robustness(args, *ref, *findings, session)
                            : print_table(args, *ref, *findings, session);
  }
  return finish(session, args.common, code);
}

CLI::App* add_compare(CLI::App& app, CompareArgs& args) {
  CLI::App* sub = app.add_subcommand(
      "compare", "solve Model 1 and Model 2 in the reference's cases; print the paper's table");
  sub->add_option("FILE", args.files, "one model (two variants) or two model files")
      ->required()
      ->expected(1, 2);
  sub->add_option("--reference", args.reference, "the published table (CSV)")->required();
  sub->add_option("--findings", args.findings,
                  "the study's findings (JSON), evaluated on the table (docs/cli.md)");
  sub->add_option("--model1", args.model1, "Model 1's variant NAME=VALUE (repeatable)");
  sub->add_option("--model2", args.model2, "Model 2's variant NAME=VALUE (repeatable)");
  sub->add_option("--model1-set", args.model1_sets, "Model 1's param NAME=VALUE");
  sub->add_option("--model2-set", args.model2_sets, "Model 2's param NAME=VALUE");
  sub->add_option("--side", args.side, "the side of a mirrored pair to report (radial)");
  sub->add_option("--solver", args.solver, "newton (default) or relax")
      ->check(CLI::IsMember({"newton", "relax"}));
  sub->add_option("--format", args.format, "table (default), csv, json, or svg (a bar chart)")
      ->check(CLI::IsMember({"table", "csv", "json", "svg"}));
  sub->add_option("-o,--output", args.output, "write here (whole or not at all) instead of stdout");
  sub->add_option("--perturb", args.perturb, "robustness: a length param to perturb (repeatable)");
  sub->add_option("--samples", args.samples, "robustness: number of perturbed geometries")
      ->check(CLI::Range(0, 1 << 24));
  sub->add_option("--amplitude", args.amplitude, "robustness: largest offset, mm (2)")
      ->check(CLI::Range(0.0, 1e6));
  sub->add_option("--seed", args.seed, "robustness: random seed (1)");
  add_common_options(*sub, args.common);
  return sub;
}

CLI::App* add_svg(CLI::App& app, SvgArgs& args);

CompareCommands::CompareCommands(CLI::App& app)
    : compare_cmd_(add_compare(app, compare_)), svg_cmd_(add_svg(app, svg_)) {}

}  // namespace sinew::cli
