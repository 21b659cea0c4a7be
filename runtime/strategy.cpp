#include "runtime/strategy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "runtime/equilibrium.hpp"
#include "runtime/floor.hpp"
#include "runtime/newton_setup.hpp"
#include "runtime/setup_cache.hpp"
#include "runtime/solvers.hpp"

namespace sinew::runtime {
namespace {

using Setup = std::shared_ptr<const NewtonSetup>;

bool constant_ea(const PackedLaw& law) {
  return (law.kind == ir::LawKind::linear || law.kind == ir::LawKind::tension_linear) &&
         !law.constant_volume;
}

/// A strategy's outcome: its report (already checked) and its final state.
struct Outcome {
  SolveReport report;
  Workspace state;
  bool at_law_floor = false;  ///< passed only within the floor with the laws' rounding
  bool ok() const { return report.converged(); }
  bool clean() const { return ok() && !at_law_floor; }
};

Attempt attempt_of(std::string strategy, const SolveReport& r, int relax_iterations = 0) {
  return {std::move(strategy), r.status, r.iterations, relax_iterations, r.residual, r.detail};
}

/// The solver's final state moved out (copied when the solver goes on: `reuse`) and checked
/// in its scratch.
Outcome finish(NewtonSolver& solver, SolveReport report, const Model& model, double tol,
               bool reuse = false) {
  Outcome out{std::move(report), reuse ? solver.workspace() : std::move(solver.workspace())};
  check_report(model, out.state, tol, out.report, &solver.scratch(), &out.at_law_floor);
  return out;
}

Outcome direct(const Model& model, const SolverOptions& options, const Setup& setup) {
  NewtonSolver solver(model, options, setup);
  return finish(solver, solver.run(), model, options.tolerance);
}

/// The loads of `base` times lambda: point loads, force sources, Hill activations.
void scale_loads(const Model& base, double lambda, Model& scaled) {
  scaled.load = lambda * base.load;
  for (size_t e = 0; e < base.elements(); ++e) {
    scaled.laws[e].force = lambda * base.laws[e].force;
    if (base.laws[e].kind == ir::LawKind::hill)
      scaled.laws[e].activation = lambda * base.laws[e].activation;
  }
}

/// Load continuation from the unloaded start: stages of growing load, each solved from the
/// last one's equilibrium; a failed stage is retried with half the increment.
Outcome continuation(const Model& model, const SolverOptions& options, const Setup& setup) {
  const int cap = options.max_iterations > 0 ? options.max_iterations : kNewtonDefaultCap;
  SolverOptions stage_options = options;
  stage_options.max_iterations = std::min(cap, 200);
  Model scaled = model;
  NewtonSolver solver(scaled, stage_options, setup);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof);
  double lambda = 0, step = 0.25;
  int iterations = 0;
  SolveReport last;
  for (int stage = 0; stage < 48 && step >= 1.0 / 512 && iterations < 4 * cap; ++stage) {
    const double next = std::min(1.0, lambda + step);
    scale_loads(model, next, scaled);
    solver.restart(q);
    last = solver.run();
    iterations += last.iterations;
    const bool reached = last.converged() || (next < 1 && last.status == Status::mechanism);
    if (!reached) {
      step *= 0.5;
      continue;
    }
    lambda = next;
    q = solver.workspace().q;
    if (lambda >= 1) break;
    step = std::min(2 * step, 0.5);
  }
  if (lambda < 1 && last.converged()) last.status = Status::max_iterations;
  if (lambda < 1)
    last.detail = fmt::format("the load could be raised to {:.3g} of its value only", lambda);
  last.iterations = iterations;
  return finish(solver, std::move(last), model, options.tolerance);
}

/// The elements slack at the start geometry (a tension-only law whose L0 exceeds its start
/// length), with their start lengths, mm.
std::vector<std::pair<size_t, double>> slack_at_start(const Model& model) {
  Workspace ws;
  init_workspace(model, ws);
  evaluate(model, ws, /*with_energy=*/false);
  std::vector<std::pair<size_t, double>> out;
  for (size_t e = 0; e < model.elements(); ++e) {
    const ir::LawKind k = model.laws[e].kind;
    if (model.compresses[e] || k == ir::LawKind::force_source || k == ir::LawKind::hill) continue;
    if (model.laws[e].rest_length > ws.length[e] * (1 + 1e-9)) out.emplace_back(e, ws.length[e]);
  }
  return out;
}

/// Slack continuation: strands slack at the start carry no stiffness there, so a loaded
/// network of them (a hanging chain) gives newton nothing to stand on. Their rest lengths go
/// from slightly below their start lengths (taut: stiff, the equilibrium near the start) to
/// their L0 in stages, each solved from the last one's equilibrium at the full load.
Outcome slack_continuation(const Model& model, const SolverOptions& options,
                           const std::vector<std::pair<size_t, double>>& slack,
                           const Setup& setup) {
  const int cap = options.max_iterations > 0 ? options.max_iterations : kNewtonDefaultCap;
  SolverOptions stage_options = options;
  stage_options.max_iterations = std::min(cap, 200);
  // Stages on the way need not be balanced to the last digit, only well enough to start the
  // next one from; the last stage is solved to the caller's tolerance.
  SolverOptions last_options = stage_options;
  stage_options.tolerance = std::max(options.tolerance, 1e-6);
  // A stiff strand whose sag changes is a hard path for newton (a small transverse move
  // changes its length, and so its tension, at second order times EA): the slack is let out
  // with EA capped at 1000 x the model's total load, which is then raised 4x a stage.
  double total = model.load.size() ? model.load.colwise().norm().sum() : 0.0;
  for (const PackedLaw& law : model.laws) total += std::abs(law.force);
  double ea_cap = total > 0 ? 1e3 * total : INFINITY;
  Model staged = model;
  NewtonSolver loose(staged, stage_options, setup);
  NewtonSolver tight(staged, last_options, setup);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof);
  double lambda = -0.1, step = 0.25;  // -0.1: pretensioned by a tenth of the slack
  auto set_stage = [&]() {
    for (const auto& [e, start] : slack) {
      staged.laws[e].rest_length = start + lambda * (model.laws[e].rest_length - start);
      staged.laws[e].ea = std::min(model.laws[e].ea, ea_cap);
    }
  };
  auto capped = [&]() {
    for (const auto& [e, start] : slack)
      if (model.laws[e].ea > ea_cap) return true;
    return false;
  };
  bool first = true;
  int iterations = 0;
  SolveReport last;
  for (int stage = 0; stage < 160 && step >= 1.0 / 1024 && iterations < 20 * cap; ++stage) {
    const double before = lambda;
    if (!first) lambda = std::min(1.0, lambda + step);
    if (before >= 1) ea_cap *= 4;  // the slack is out: now the stiffness
    set_stage();
    const bool final = lambda >= 1 && !capped();
    NewtonSolver& solver = final ? tight : loose;
    solver.restart(q);
    last = solver.run();
    iterations += last.iterations;
    if (!last.converged()) {
      if (first || before >= 1) break;
      lambda = before;
      step *= 0.5;
      continue;
    }
    first = false;
    q = solver.workspace().q;
    if (final) break;
    step = std::min(2 * step, 0.5);
  }
  const bool done = lambda >= 1 && !capped() && last.converged();
  if (!done && last.converged()) last.status = Status::max_iterations;
  if (lambda < 1)
    last.detail = fmt::format("the slack strands could be let out to {:.3g} of their slack only",
                              std::max(lambda, 0.0));
  else if (!done)
    last.detail =
        fmt::format("the slack strands' stiffness could be raised to {:.3g} N only", ea_cap);
  last.iterations = iterations;
  lambda = 1;
  ea_cap = INFINITY;
  set_stage();
  return finish(done ? tight : loose, std::move(last), model, options.tolerance);
}

/// relax from the start geometry, then newton from where it stopped; once more from a
/// tighter relax when the polish fails. relax's iterations are bounded by the model's size.
Outcome relaxed(const Model& model, const SolverOptions& options, const Setup& setup,
                int& relax_iterations) {
  SolverOptions ro = options;
  ro.solver = SolverKind::relax;
  const double work = static_cast<double>(std::max<size_t>(model.path_nodes.size(), 1));
  ro.max_iterations = static_cast<int>(std::clamp(4e7 / work, 2000.0, 2e5));
  Workspace rws;
  init_workspace(model, rws);
  NewtonSolver polish(model, options, setup);
  Outcome out;
  out.report.status = Status::non_finite;
  out.report.detail = "relax reached a non-finite position";
  relax_iterations = 0;
  for (int round = 0; round < 2; ++round, ro.threshold *= 1e-2) {
    const SolveReport r = relax(model, rws, ro);
    relax_iterations += r.iterations;
    if (!rws.q.allFinite()) {
      out.state = rws;
      break;
    }
    polish.restart(rws.q);
    out = finish(polish, polish.run(), model, options.tolerance, /*reuse=*/true);
    if (out.ok() || !r.converged()) break;
  }
  return out;
}

/// N/mm: the scale of the soft directions: the softest EA-based element's EA / L0, or the
/// stiffness at which the largest load or force source strains the longest element by 1
/// when that is softer. 0 when the model has neither.
double soft_scale(const Model& model) {
  double force = model.load.size() ? model.load.colwise().norm().maxCoeff() : 0.0, length = 0;
  double softest = INFINITY;
  for (size_t e = 0; e < model.elements(); ++e) {
    const PackedLaw& law = model.laws[e];
    force = std::max(force, std::abs(law.force));
    if (law.kind == ir::LawKind::hill) force = std::max(force, law.p[0]);
    length = std::max(length, law.rest_length);
    if (law.ea > 0 && law.rest_length > 0) softest = std::min(softest, law.ea / law.rest_length);
  }
  const double loaded = length > 0 && force > 0 ? force / length : INFINITY;
  const double soft = std::min(softest, loaded);
  return std::isfinite(soft) ? soft : 0.0;
}

/// Constant-EA laws (linear, tension-only linear) whose EA / L0 exceeds kStiff times the soft
/// scale: beyond what a double-precision Newton step resolves well beside the soft directions.
constexpr double kStiff = 1e4;
std::vector<size_t> stiff_elements(const Model& model, double soft) {
  std::vector<size_t> out;
  if (!(soft > 0)) return out;
  for (size_t e = 0; e < model.elements(); ++e)
    if (constant_ea(model.laws[e]) && model.laws[e].ea / model.laws[e].rest_length > kStiff * soft)
      out.push_back(e);
  return out;
}

/// The capped laws balance to the tolerance over the cap (1e-9 N / (1e4 x soft), ~1e-11 mm),
/// coarser than the rounding of a length (~1e-14 mm), across which a 1e22 Pa element's true
/// law moves by thousands of newtons: the check would find that length's tension wrong. So,
/// once the tensions have settled, each stiff element's cap is raised (100x a round, its L0'
/// re-derived so that it carries the same tension) until the tolerance strains it by a tenth
/// of its length's rounding (EA' dl / L0 >= 10 tol), or to its true EA; solved again each
/// round from the last state (a round that fails goes back to the last caps and their state).
void stiffen(const Model& model, const SolverOptions& options, const std::vector<size_t>& stiff,
             Model& capped, NewtonSolver& solver, SolveReport& last, int& iterations) {
  for (int round = 0; round < 12; ++round) {
    const Workspace& ws = solver.workspace();
    const std::vector<PackedLaw> before = capped.laws;
    bool raised = false;
    for (size_t e : stiff) {
      const PackedLaw& law = model.laws[e];
      const double dl = length_rounding(model, ws, e);
      const double want =
          dl > 0 ? std::min(law.ea, 10 * options.tolerance * law.rest_length / dl) : law.ea;
      const double ea = capped.laws[e].ea, t = ws.tension[e];
      if (ea >= want || !(t + ea > 0.1 * ea)) continue;
      const double next = std::min(want, 100 * ea);
      capped.laws[e].ea = next;
      capped.laws[e].rest_length = next * law.rest_length * (1 + t / law.ea) / (t + next);
      raised = true;
    }
    if (!raised) return;
    const Eigen::VectorXd q = ws.q;
    solver.restart(q);
    SolveReport next = solver.run();
    iterations += next.iterations;
    if (next.converged()) {
      last = std::move(next);
      continue;
    }
    // Not solved at the raised caps: back to the last ones and their (balanced) state.
    capped.laws = before;
    solver.restart(q);
    last = solver.run();
    iterations += last.iterations;
    return;
  }
}

/// The stiff limit: each stiff element gets a stiffness capped at kCap times the soft scale
/// and a rest length L0' chosen so that, at the length its true law gives for the tension it
/// carries (l* = L0 (1 + T / EA)), the capped law carries the same T: L0' = EA' l* / (T + EA').
/// Solved again from there until the tensions settle (an augmented-Lagrangian iteration:
/// each round shrinks the error by about the soft stiffness over the cap). The result is
/// checked against the true model.
constexpr double kCap = kStiff;
Outcome stiff_limit(const Model& model, const SolverOptions& options,
                    const std::vector<size_t>& stiff, double soft, const Setup& setup) {
  Model capped = model;
  for (size_t e : stiff) capped.laws[e].ea = kCap * soft * model.laws[e].rest_length;
  NewtonSolver solver(capped, options, setup);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof);
  SolveReport last;
  int iterations = 0;
  std::vector<double> before(model.elements(), INFINITY);
  const int cap = options.max_iterations > 0 ? options.max_iterations : kNewtonDefaultCap;
  for (int round = 0; round < 30 && iterations < 4 * cap; ++round) {
    solver.restart(q);
    last = solver.run();
    iterations += last.iterations;
    if (!last.converged()) break;
    const Workspace& ws = solver.workspace();
    q = ws.q;
    double change = 0;
    for (size_t e : stiff) {
      const double t = ws.tension[e], ea = model.laws[e].ea, capped_ea = capped.laws[e].ea;
      const double l_star = model.laws[e].rest_length * (1 + t / ea);
      if (t + capped_ea > 0.1 * capped_ea)  // else a compression the cap cannot carry: keep L0'
        capped.laws[e].rest_length = capped_ea * l_star / (t + capped_ea);
      change = std::max(change, std::abs(t - before[e]));
      before[e] = t;
    }
    if (change < 0.1 * options.tolerance) break;
  }
  if (last.converged()) stiffen(model, options, stiff, capped, solver, last, iterations);
  last.iterations = iterations;
  return finish(solver, std::move(last), model, options.tolerance);
}

void name_result(SolveReport& report, std::string strategy, std::vector<Attempt> attempts) {
  report.strategy = std::move(strategy);
  report.attempts = std::move(attempts);
}

}  // namespace

bool check_report(const Model& model, const Workspace& ws, double tolerance, SolveReport& report,
                  Workspace* scratch, bool* through_laws) {
  if (through_laws) *through_laws = false;
  if (!report.converged()) return false;
  const EquilibriumCheck check = check_equilibrium(model, ws, tolerance, scratch);
  report.checked_residual = check.residual;
  report.checked = check.ok;
  if (check.ok && check.through_laws) {
    if (through_laws) *through_laws = true;
    if (check.floor > report.floor) {
      report.floor = check.floor;
      report.worst_node = ir::NodeId(check.node);
    }
  }
  if (check.ok) return true;
  report.status = Status::unverified;
  if (check.node >= 0) report.worst_node = ir::NodeId(check.node);
  report.detail =
      fmt::format("the solver stopped as converged, but the independent check found {}", check.why);
  return false;
}

SolveReport solve_newton(const Model& model, const SolverOptions& options, Workspace& out,
                         SetupCache* setups) {
  // One set-up for every strategy: their models differ from `model` in numbers only.
  const Setup setup = setups ? setups->setup(model, options.factorization)
                             : build_setup(model, options.factorization);
  std::vector<Attempt> attempts;
  Outcome first = direct(model, options, setup);
  attempts.push_back(attempt_of("newton", first.report));
  auto give = [&](Outcome& chosen, std::string strategy) {
    out = std::move(chosen.state);
    name_result(chosen.report, std::move(strategy), std::move(attempts));
    return chosen.report;
  };
  if (first.clean() || model.dof == 0) return give(first, "newton");
  // A result passed only at the floor of the laws' rounding is kept while the next
  // strategies look for one that meets the tolerance; it is given when none does.
  Outcome kept;
  std::string kept_strategy;
  if (first.ok()) kept = std::move(first), kept_strategy = "newton";
  auto tried = [&](const char* name, Outcome next) {
    attempts.push_back(attempt_of(name, next.report));
    if (next.ok() && kept_strategy.empty()) {
      kept_strategy = name;
      kept = std::move(next);
      return kept.clean();
    }
    if (!next.clean()) return false;
    kept = std::move(next);
    kept_strategy = name;
    return true;
  };
  const double soft = soft_scale(model);
  const std::vector<size_t> stiff = stiff_elements(model, soft);
  bool done =
      !stiff.empty() && tried("stiff-limit", stiff_limit(model, options, stiff, soft, setup));
  done = done || tried("continuation", continuation(model, options, setup));
  if (!done) {
    const auto slack = slack_at_start(model);
    done = !slack.empty() &&
           tried("slack-continuation", slack_continuation(model, options, slack, setup));
  }
  if (!done) {
    int relax_iterations = 0;
    Outcome next = relaxed(model, options, setup, relax_iterations);
    attempts.push_back(attempt_of("relax+newton", next.report, relax_iterations));
    if (next.clean() || (next.ok() && kept_strategy.empty()))
      kept = std::move(next), kept_strategy = "relax+newton";
  }
  if (!kept_strategy.empty()) return give(kept, kept_strategy);
  return give(first, "newton");
}

void check_relax_mechanism(const Model& model, const Workspace& ws, const SolverOptions& options,
                           SolveReport& report) {
  if (!report.converged() || model.dof == 0) return;
  // Tensions within relax's threshold of 0 count as none (its unloaded nodes are held, as
  // newton holds those within its tolerance): a node held only by such a strand is as
  // undetermined as relax's answer, not a mechanism.
  SolverOptions at_threshold = options;
  at_threshold.tolerance = options.threshold;
  NewtonSolver newton(model, at_threshold);
  newton.check_mechanism_at(ws.q, report);
}

}  // namespace sinew::runtime
