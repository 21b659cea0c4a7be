// The two solvers over a packed Model. Both stop on the same measure: the largest generalized
// force (N) on any node's free coordinates. Internal to runtime/ and its tests.
#pragma once
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "runtime/packed.hpp"
#include "runtime/solve.hpp"
#include "runtime/state.hpp"

namespace sinew::runtime {

struct NewtonSetup;

inline constexpr int kRelaxDefaultCap = 200000;
inline constexpr int kNewtonDefaultCap = 500;

/// The paper's relaxation: per iteration every node moves by under_relaxation x its
/// generalized force / its stiffness, then contacts are pushed out. ws must be initialised.
SolveReport relax(const Model& model, Workspace& ws, const SolverOptions& options);

/// The results of the state `ws` of `model` (lowered from `ir_model`) with its report: the
/// zero-length-pull check (tensions above `min_tension`, N), node / element / surface / wrap
/// results and the surface findings. `name` is left empty.
CaseResult collect_result(const ir::Model& ir_model, const Model& model, const Workspace& ws,
                          SolveReport report, double min_tension);

/// Damped Newton on the total potential energy. Set-up (pattern, ordering, workspace)
/// allocates; iterate() does not. `setup`: the shape's kept set-up (newton_setup.hpp; it must
/// be that of shape_of(model, options.factorization)), else one is built for this solver;
/// either way the solver computes the same, bit for bit.
class NewtonSolver {
 public:
  NewtonSolver(const Model& model, const SolverOptions& options,
               std::shared_ptr<const NewtonSetup> setup = nullptr);
  ~NewtonSolver();
  NewtonSolver(const NewtonSolver&) = delete;
  NewtonSolver& operator=(const NewtonSolver&) = delete;

  Workspace& workspace();
  /// The line search's scratch state, free between iterations (the independent check uses it
  /// rather than allocating a workspace of its own).
  Workspace& scratch();
  /// Starts again from coordinates q (mm), forgetting the iteration count, the damping and
  /// the stop state: the pattern and ordering are kept. The model may have changed its loads
  /// and laws since (load continuation), not its structure.
  void restart(const Eigen::VectorXd& q);
  /// Reads again the numbers the set-up took from the model (which loads are non-zero, the
  /// nodes' bases) and restores the factor's backend as set up: a caller that changed the
  /// model's numbers arbitrarily (KeptSolver) calls it before restart(). The strategies,
  /// which change loads by a positive factor, rest lengths and EA, need not.
  void refresh();
  /// One Newton iteration from the current state; false once finished (converged or failed).
  bool iterate();
  /// Iterates to the end and fills the report (mechanism check at equilibrium).
  SolveReport run();
  /// The mechanism check of run() at coordinates q (mm), e.g. another solver's equilibrium:
  /// when the stiffness there is singular, `report` becomes a mechanism (status, node, free
  /// direction, detail); nothing else in it changes.
  void check_mechanism_at(const Eigen::VectorXd& q, SolveReport& report);
  /// For tests: the Hessian newton assembles at the current state, dof x dof, dense,
  /// undamped (N/mm); `exact`: with the curvature terms of wraps and contacts (what an
  /// iteration tries first), else the PSD model. Allocates.
  Eigen::MatrixXd hessian(bool exact);
  /// The full Hessian of the potential energy at coordinates q (N/mm; stability.hpp): the
  /// exact one with the geometric part T / l (I - u u^T) of struts in compression (negative)
  /// and negative tangents kept, contacts' curvature softening left out; the upper triangle, rows
  /// and columns permuted by permutation() (dof i is row permutation()[i]). workspace() is then the
  /// state at q.
  const Eigen::SparseMatrix<double>& full_hessian_at(const Eigen::VectorXd& q);
  const std::vector<int>& permutation() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sinew::runtime
