// A solver kept between solves (the API's sinew::Solver): one case of a verified IR lowered
// once, newton's set-up (pattern, ordering, symbolic factorisation: newton_setup.hpp) built
// once and shared by the warm solver and every cold solve, and each solve warm-started from
// the last equilibrium. The caller changes numbers in model() (loads, law settings, rest
// lengths, EA, grounded positions), never its structure. What the warm solver read from the
// numbers when it was made (which loads are non-zero, the bases) is read again every solve.
//
// Trust: a warm solve is accepted only when it converged and passed the independent check
// (equilibrium.hpp); otherwise the solve is done again with newton's whole strategy ladder
// from the start geometry, exactly as solve_case() does.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <optional>

#include "ir/model.hpp"
#include "runtime/packed.hpp"
#include "runtime/setup_cache.hpp"
#include "runtime/solve.hpp"

namespace sinew::runtime {

class NewtonSolver;

class KeptSolver {
 public:
  /// `ir_model` must outlive the solver. Precondition: it passed ir::verify.
  KeptSolver(const ir::Model& ir_model, std::optional<ir::CaseId> which,
             const SolverOptions& options);
  ~KeptSolver();
  KeptSolver(const KeptSolver&) = delete;
  KeptSolver& operator=(const KeptSolver&) = delete;

  /// The packed model to change between solves (numbers only).
  Model& model() { return model_; }
  const Model& lowered() const { return lowered_; }
  /// Back to the lowered case's numbers; the last equilibrium stays the warm start.
  void reset() { model_ = lowered_; }
  /// Replaces the lowered case (same structure: e.g. the IR compiled again with other param
  /// values); the changes made since are lost. Returns false, changing nothing, when the
  /// structure differs.
  bool rebase(const ir::Model& ir_model);

  /// Solves the current numbers, from the last equilibrium when `warm` (relax always starts
  /// from the start geometry).
  CaseResult solve(bool warm = true);

  int warm_solves() const { return warm_; }
  int cold_solves() const { return cold_; }

 private:
  CaseResult solve_cold();

  const ir::Model* ir_;
  std::optional<ir::CaseId> which_;
  SolverOptions options_;
  Model lowered_;         ///< the case as compiled
  Model model_;           ///< with the caller's changes; newton_ refers to it
  SetupCache setups_{1};  ///< the one shape's set-up
  std::unique_ptr<NewtonSolver> newton_;
  Eigen::VectorXd last_q_;  ///< the last accepted equilibrium, empty before the first
  int warm_ = 0, cold_ = 0;
};

/// Do a and b have the same structure (nodes, kinds, dofs, paths, wraps, contacts, laws'
/// kinds) and the same shape for newton's set-up (newton_setup.hpp: also which insertion
/// weights are zero)?
bool same_structure(const Model& a, const Model& b);

}  // namespace sinew::runtime
