#include "runtime/kept.hpp"

#include "runtime/newton_setup.hpp"
#include "runtime/solvers.hpp"
#include "runtime/strategy.hpp"

namespace sinew::runtime {

KeptSolver::KeptSolver(const ir::Model& ir_model, std::optional<ir::CaseId> which,
                       const SolverOptions& options)
    : ir_(&ir_model),
      which_(which),
      options_(options),
      lowered_(lower(ir_model, which)),
      model_(lowered_) {}

KeptSolver::~KeptSolver() = default;

bool same_structure(const Model& a, const Model& b) {
  if (a.nodes() != b.nodes() || a.elements() != b.elements() || a.dof != b.dof) return false;
  if (a.dof_count != b.dof_count || a.source != b.source || a.path_nodes != b.path_nodes ||
      a.path_begin != b.path_begin || a.seg_wrap != b.seg_wrap || a.seg_wraps != b.seg_wraps)
    return false;
  if (a.wraps.size() != b.wraps.size() || a.contacts.size() != b.contacts.size() ||
      a.surfaces.size() != b.surfaces.size() || a.table_points.size() != b.table_points.size())
    return false;
  for (size_t i = 0; i < a.wraps.size(); ++i)
    if (a.wraps[i].surface != b.wraps[i].surface || a.wraps[i].side != b.wraps[i].side)
      return false;
  for (size_t i = 0; i < a.contacts.size(); ++i)
    if (a.contacts[i].node != b.contacts[i].node || a.contacts[i].surface != b.contacts[i].surface)
      return false;
  for (size_t e = 0; e < a.elements(); ++e)
    if (a.laws[e].kind != b.laws[e].kind) return false;
  return shape_of(a, Factorization::automatic) == shape_of(b, Factorization::automatic);
}

bool KeptSolver::rebase(const ir::Model& ir_model) {
  Model next = lower(ir_model, which_);
  if (!same_structure(next, lowered_)) return false;
  ir_ = &ir_model;
  lowered_ = std::move(next);
  model_ = lowered_;
  return true;
}

CaseResult KeptSolver::solve_cold() {
  ++cold_;
  Workspace state;
  SolveReport report;
  const bool relax_kind = options_.solver == SolverKind::relax;
  if (relax_kind) {
    init_workspace(model_, state);
    report = relax(model_, state, options_);
    check_report(model_, state, options_.threshold, report);
    check_relax_mechanism(model_, state, options_, report);
  } else {
    report = solve_newton(model_, options_, state, &setups_);
    if (report.converged()) last_q_ = state.q;
  }
  return collect_result(*ir_, model_, state, std::move(report),
                        relax_kind ? options_.threshold : options_.tolerance);
}

CaseResult KeptSolver::solve(bool warm) {
  CaseResult out;
  if (options_.solver == SolverKind::relax || last_q_.size() == 0 || model_.dof == 0) {
    out = solve_cold();
  } else {
    if (!newton_)
      newton_ = std::make_unique<NewtonSolver>(model_, options_,
                                               setups_.setup(model_, options_.factorization));
    newton_->refresh();
    newton_->restart(warm ? last_q_ : Eigen::VectorXd::Zero(model_.dof));
    SolveReport report = newton_->run();
    const bool ok =
        check_report(model_, newton_->workspace(), options_.tolerance, report, &newton_->scratch());
    if (ok) {
      ++warm_;
      report.strategy = warm ? "newton (warm)" : "newton (kept)";
      report.attempts = {
          Attempt{report.strategy, report.status, report.iterations, 0, report.residual, {}}};
      last_q_ = newton_->workspace().q;
      out =
          collect_result(*ir_, model_, newton_->workspace(), std::move(report), options_.tolerance);
    } else {
      out = solve_cold();
    }
  }
  out.name = which_ ? ir_->cases.at(which_->index()).name : "default";
  return out;
}

}  // namespace sinew::runtime
