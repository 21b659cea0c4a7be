// `sinew compare --samples N --perturb P ... --findings F`: how often a study's findings survive
// random offsets (uniform in +-amplitude mm, seeded) of uncertain params.
#include <fmt/format.h>

#include <cstdio>
#include <random>

#include "apps/sinew/compare_commands.hpp"
#include "apps/sinew/compare_findings.hpp"
#include "apps/sinew/compare_run.hpp"
#include "batch/batch_run.hpp"
#include "engine/pipeline.hpp"
#include "engine/solve_report.hpp"
#include "report/engine_names.hpp"
#include "report/output.hpp"
#include "support/json_writer.hpp"

namespace sinew::cli {

std::optional<std::array<compare::ModelRun, 2>> solve_both_for_robustness(
    const CompareArgs& args, const std::vector<compare::ReferenceRow>& ref,
    const std::vector<std::string>& extra_sets, Session& session);

namespace {

// A uniform number in [-1, 1] from 53 random bits (the same on every platform).
double symmetric_unit(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2.0 - 1.0;
}

struct Tally {
  std::string name;
  int held = 0, evaluated = 0;
  void add(const std::optional<bool>& v) {
    if (!v) return;
    ++evaluated;
    held += *v ? 1 : 0;
  }
};

// The param's written value (mm) in Model 1, or nullopt (reported) when it has none.
std::optional<double> param_value(const ir::Model& m, const std::string& name, Session& session) {
  for (const auto& p : m.params)
    if (p.name == name) return p.value;
  session.diags().emit_global(
      support::Code::bad_option_value,
      fmt::format("`--perturb {}`: the model has no param `{}`", name, name));
  return std::nullopt;
}

// Why a sample failed, on one line (`S7001 ...: no equilibrium ...`), for its row and stderr:
// the compile error, or the diagnostic of the first case that did not solve.
std::string failure_reason(const CompareArgs& args,
                           const std::optional<std::array<compare::ModelRun, 2>>& runs,
                           Session& quiet) {
  if (runs) {
    runtime::SolverOptions solver = solver_options(args.common, args.solver);
    for (const auto& run : *runs)
      for (const auto& r : run.results)
        if (!r.report.converged()) {
          report_unsolved(run.model, r, solver, quiet.diags());
          return fmt::format("model `{}`, case {}: {}", run.model.source, r.name,
                             batch::first_diagnostic(quiet));
        }
  }
  return batch::first_diagnostic(quiet);
}

// A CSV field: quoted when it holds a comma or a quote (RFC 4180).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

// The CSV header: one column per finding (1 held, 0 failed, empty unknown), one per value.
std::string csv_header(const CompareArgs& args, const std::vector<compare::Finding>& findings) {
  std::string h = "sample,converged";
  for (const auto& f : findings) h += "," + f.id;
  for (const auto& f : findings)
    if (f.value) h += "," + f.id + "_value";
  for (const auto& p : args.perturb) h += "," + p + "_mm";
  return h + ",reason\n";
}

}  // namespace

int run_robustness(const CompareArgs& args, const std::vector<compare::ReferenceRow>& ref,
                   const std::vector<compare::Finding>& findings, Session& session) {
  auto base = solve_both_for_robustness(args, ref, {}, session);
  if (!base) return kErrors;
  std::vector<double> defaults;
  for (const auto& p : args.perturb) {
    auto v = param_value((*base)[0].model, p, session);
    if (!v) return kUsage;
    defaults.push_back(*v);
  }
  std::mt19937_64 rng(args.seed);
  std::vector<Tally> tally;
  for (const auto& f : findings) tally.push_back({f.id});
  int failed = 0;
  std::string rows = csv_header(args, findings);
  for (int s = 0; s < args.samples; ++s) {
    std::vector<std::string> sets;
    std::vector<double> values;
    for (size_t i = 0; i < args.perturb.size(); ++i) {
      values.push_back(defaults[i] + args.amplitude * symmetric_unit(rng));
      sets.push_back(fmt::format("{}={:.6f}mm", args.perturb[i], values.back()));
    }
    Session quiet;  // each sample's diagnostics stay local; a failure is counted
    auto runs = solve_both_for_robustness(args, ref, sets, quiet);
    bool ok = runs && (*runs)[0].all_converged() && (*runs)[1].all_converged();
    std::vector<compare::FindingResult> f(findings.size());
    if (ok) {
      compare::Table table = compare::compare_runs(ref, (*runs)[0], (*runs)[1]);
      for (size_t k = 0; k < findings.size(); ++k)
        f[k] = compare::evaluate(findings[k], table, compare::Values::simulated);
    }
    failed += ok ? 0 : 1;
    std::string reason = ok ? std::string() : failure_reason(args, runs, quiet);
    if (!ok) {         // as it happens, not only as a 0 in the table
      std::string at;  // the values the sample ran with, to re-run it by `--set`
      for (const std::string& set : sets) at += " --set " + set;
      std::fprintf(stderr, "compare: sample %d (%s) failed: %s\n", s, at.c_str() + 1,
                   reason.c_str());
      std::fflush(stderr);
    }
    rows += fmt::format("{},{}", s, ok ? 1 : 0);
    for (size_t k = 0; k < findings.size(); ++k) {
      tally[k].add(f[k].holds);
      rows += f[k].holds ? (*f[k].holds ? ",1" : ",0") : ",";
    }
    for (size_t k = 0; k < findings.size(); ++k)
      if (findings[k].value)
        rows += f[k].value ? fmt::format(",{:.6g}", *f[k].value) : std::string(",");
    for (double v : values) rows += fmt::format(",{:.6f}", v);  // as run: `--set` them again
    rows += "," + csv_field(reason) + "\n";
  }
  std::string text;
  if (args.format == "json") {
    support::JsonWriter w;
    w.begin_object().field("sinew_robustness_version", 1).field("samples", args.samples);
    w.field("amplitude_mm", args.amplitude).field("seed", static_cast<int64_t>(args.seed));
    w.field("failed", failed).key("params").begin_array();
    for (const auto& p : args.perturb) w.value(p);
    w.end_array().key("findings").begin_object();
    for (const Tally& t : tally)
      w.key(t.name)
          .begin_object()
          .field("held", t.held)
          .field("evaluated", t.evaluated)
          .end_object();
    w.end_object().end_object();
    text = w.take() + "\n";
  } else if (args.format == "csv") {
    text = rows;
  } else {
    text = fmt::format("{} samples, offsets uniform in +-{} mm (seed {}) on: {}\n", args.samples,
                       args.amplitude, args.seed, fmt::join(args.perturb, ", "));
    text += fmt::format("{} samples failed to compile or reach equilibrium\n", failed);
    for (const Tally& t : tally)
      text += fmt::format("{:<28} held in {:>4} of {:>4} ({:.0f} %)\n", t.name, t.held, t.evaluated,
                          t.evaluated ? 100.0 * t.held / t.evaluated : 0.0);
    if (findings.empty()) text += "no findings counted (give them with --findings FILE)\n";
  }
  if (!write_output(text, args.output, session)) return kUsage;
  return failed ? kNotConverged : kOk;
}

}  // namespace sinew::cli
