// newton's strategies (internal to runtime/; docs/physics.md, "When newton fails"): a direct
// solve from the model's start geometry; load continuation from the unloaded state; relax,
// polished by newton. Each result is accepted only after the independent check
// (equilibrium.hpp); the report names the strategy that succeeded and lists every attempt.
#pragma once
#include "runtime/packed.hpp"
#include "runtime/solve.hpp"
#include "runtime/state.hpp"

namespace sinew::runtime {

class SetupCache;

/// Solves `model` with newton's strategies in turn; `out` receives the final state (of the
/// successful strategy, or of the direct solve when none succeeded). Every strategy's solver
/// shares one set-up of the model's shape: from `setups` when given (kept there), else built.
SolveReport solve_newton(const Model& model, const SolverOptions& options, Workspace& out,
                         SetupCache* setups = nullptr);

/// The independent check applied to a report that says converged: on failure the status
/// becomes `unverified` and the detail says why; passed within a rounding floor above the
/// tolerance, the report's `floor` and `worst_node` say where. Returns whether it passed;
/// `through_laws` (when given) whether only within the floor with the laws' rounding.
/// `scratch`: as check_equilibrium's.
bool check_report(const Model& model, const Workspace& ws, double tolerance, SolveReport& report,
                  Workspace* scratch = nullptr, bool* through_laws = nullptr);

/// relax's own check lists no mechanisms: a converged relax report gets newton's mechanism
/// check at its final state (one factorisation), so a relax result never passes a free
/// direction off as an equilibrium.
void check_relax_mechanism(const Model& model, const Workspace& ws, const SolverOptions& options,
                           SolveReport& report);

}  // namespace sinew::runtime
