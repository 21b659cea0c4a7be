// Damped Newton on the total potential energy (see docs/physics.md):
//  model Hessian = sum over elements of max(dT/dl, 0) g g^T + max(T, 0) d2l/dx2 (the geometric
//  part of a strut in compression and negative tangents are dropped, so it is PSD), mapped to
//  generalized coordinates; Levenberg-Marquardt damping mu diag(H); backtracking line search
//  on the energy; active contacts get a stiff normal penalty and are projected back after a
//  step. The sparse pattern, the fill-reducing ordering and the symbolic factorisation are
//  the shape's (newton_setup.hpp): built once per solver, or once per shape and kept.
#include <fmt/format.h>

#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <utility>

#include "runtime/factor.hpp"
#include "runtime/floor.hpp"
#include "runtime/newton_setup.hpp"
#include "runtime/solvers.hpp"
#include "runtime/unloaded.hpp"

namespace sinew::runtime {
namespace {

using Eigen::Index;
using Eigen::Matrix3d;
using Eigen::Vector3d;

Index col(size_t i) { return static_cast<Index>(i); }

}  // namespace

struct NewtonSolver::Impl {
  using Sparse = Eigen::SparseMatrix<double>;

  const Model& model;
  SolverOptions options;
  std::shared_ptr<const NewtonSetup> setup;  ///< the shape's pattern, ordering and slots
  const std::vector<int>& perm;              ///< dof -> row in `hessian` (setup's ordering)
  Workspace ws;
  Workspace trial;  ///< the line search's candidate state, swapped into ws when accepted
  Sparse hessian;   ///< dof x dof, upper triangle, rows/cols permuted by `perm`
  SparseFactor factor;
  std::vector<double*> diag;               ///< dof (permuted): pointers to the diagonal values
  Eigen::VectorXd diag0;                   ///< permuted: undamped diagonal
  Eigen::VectorXd rhs, step;               ///< permuted rhs / dof-ordered Newton step, mm
  std::vector<Vector3d> grad;              ///< per path position: dl/dx of the current element
  const std::vector<uint32_t>& pair_base;  ///< the setup's scatter slots (newton_setup.hpp)
  const std::vector<uint32_t>& pair_slot;
  const std::vector<int32_t>& slots;
  std::vector<uint8_t> identity;  ///< per node: basis is the identity (a free node)
  double mu = 0;                  ///< LM damping factor (relative to diag(H))
  int iterations = 0;
  int cap = kNewtonDefaultCap;
  double best_residual = INFINITY;      ///< N: smallest residual so far
  double progress_residual = INFINITY;  ///< N: the residual at the last halving
  int best_iteration = 0;               ///< when the residual last halved
  bool stalled = false;  ///< stopped: the residual did not halve in kStall iterations
  static constexpr int kStall = 25;
  bool stalled_far = false;  ///< stopped: the residual did not halve in kStallFar iterations
  static constexpr int kStallFar = 150;
  bool done = false;
  Status status = Status::converged;
  Residual residual;
  /// Iterations use the exact curvature terms (cylinder wraps with moving tangent points,
  /// contact softening), which may be indefinite; the mechanism check uses the PSD model.
  bool exact = true;
  /// The stability check's full Hessian (stability.hpp): with the geometric part of struts in
  /// compression (negative) and negative tangents, which the solver's matrices drop.
  bool full = false;
  Incidence incidence;                ///< for the unloaded-node test at equilibrium
  RoundingFloor rounding;             ///< the rounding floor of the residual (floor.hpp)
  FloorCheck at_floor;                ///< set when the solve stopped at the floor above tolerance
  double contact_penalty = 0;         ///< N/mm: the normal spring of active contacts (assemble)
  bool corrected = false;             ///< the tensions were corrected below position resolution
  std::vector<double> saved_tension;  ///< m: tensions before a correction pass, N
  std::vector<double> original_tension;  ///< m: tensions before the first pass, N
  Eigen::Matrix3Xd move;                 ///< 3 x n: node moves of a correction step, mm
  std::vector<uint8_t> unloaded;         ///< per node: 1 when it carries no force (set at the end)
  bool holding = false;                  ///< assemble() holds idle rows (an iteration's step)

  Impl(const Model& m, const SolverOptions& o, std::shared_ptr<const NewtonSetup> given)
      : model(m),
        options(o),
        setup(given ? std::move(given) : build_setup(m, o.factorization)),
        perm(setup->perm),
        pair_base(setup->pair_base),
        pair_slot(setup->pair_slot),
        slots(setup->slots) {
    if (o.max_iterations > 0) cap = o.max_iterations;
    init_workspace(model, ws);
    init_workspace(model, trial);
    size_t longest = 2;
    for (size_t e = 0; e < model.elements(); ++e)
      longest = std::max<size_t>(longest, model.path_begin[e + 1] - model.path_begin[e]);
    grad.assign(longest, Vector3d::Zero());
    incidence = node_incidence(model);
    unloaded.assign(model.nodes(), 0);
    init_floor(model, rounding);
    saved_tension.assign(model.elements(), 0.0);
    original_tension.assign(model.elements(), 0.0);
    move = Eigen::Matrix3Xd::Zero(3, col(model.nodes()));
    adopt_setup();
    project_contacts(model, ws.q, ws.x);  // a start inside a surface begins on it
    evaluate(model, ws);
  }

  /// The solver's own copy of the set-up's pattern (its values) and analysed factor.
  void adopt_setup() {
    const auto n = static_cast<size_t>(model.dof);
    hessian = setup->hessian;
    diag.assign(n, nullptr);
    for (size_t i = 0; i < n; ++i) diag[i] = hessian.valuePtr() + setup->diag[i];
    diag0 = Eigen::VectorXd::Zero(model.dof);
    rhs = Eigen::VectorXd::Zero(model.dof);
    step = Eigen::VectorXd::Zero(model.dof);
    factor.copy_analysis(setup->factor);
    identity.assign(model.nodes(), 0);
    mark_identity();
  }

  /// Which nodes take the free-node fast path of add_pair_block (their bases are numbers).
  void mark_identity() {
    for (size_t i = 0; i < model.nodes(); ++i)
      identity[i] = model.dof_count[i] == 3 && model.basis[i].isIdentity(0) ? 1 : 0;
  }

  /// What the solver read from the model's numbers at construction, read again (the loads
  /// behind the unloaded-node test, the bases), and the factor's backend as set up (a
  /// mechanism check may have fallen back to the simplicial one): then restart(q) computes
  /// what a new solver on the same model would. Allocates only after such a fallback.
  void refresh() {
    mark_loaded(model, incidence);
    mark_identity();
    if (factor.backend() != setup->factor.backend()) factor.copy_analysis(setup->factor);
  }

  void restart(const Eigen::VectorXd& q) {
    ws.q = q;
    project_contacts(model, ws.q, ws.x);
    evaluate(model, ws);
    mu = 0;
    iterations = 0;
    best_residual = progress_residual = INFINITY;
    best_iteration = 0;
    stalled = stalled_far = done = corrected = false;
    status = Status::converged;
    residual = {};
    exact = true;
    at_floor = {};
    std::fill(unloaded.begin(), unloaded.end(), 0);
  }

  // ---- assembly ---------------------------------------------------------------------------
  void add(int r, int c, double v) {
    const int pr = perm[static_cast<size_t>(r)], pc = perm[static_cast<size_t>(c)];
    if (pr <= pc) hessian.coeffRef(pr, pc) += v;
  }

  /// Calls fn(row dof, column dof, value) for the 3x3 node block m (d2E/dx_i dx_j) mapped
  /// through both nodes' sources and bases, in the order the precomputed slots follow.
  template <class Fn>
  void for_each_generalized(size_t i, size_t j, const Matrix3d& m, Fn&& fn) const {
    for (size_t ki = 0; ki < 2; ++ki) {
      const size_t pi = static_cast<size_t>(model.source[i][ki]);
      const double wi = model.weight[i][ki];
      if (wi == 0 || model.dof_offset[pi] < 0) continue;
      for (size_t kj = 0; kj < 2; ++kj) {
        const size_t pj = static_cast<size_t>(model.source[j][kj]);
        const double wj = model.weight[j][kj];
        if (wj == 0 || model.dof_offset[pj] < 0) continue;
        const Matrix3d g = wi * wj * model.basis[pi].transpose() * m * model.basis[pj];
        for (uint8_t a = 0; a < model.dof_count[pi]; ++a)
          for (uint8_t b = 0; b < model.dof_count[pj]; ++b)
            fn(model.dof_offset[pi] + a, model.dof_offset[pj] + b, g(a, b));
      }
    }
  }

  /// Adds the node block m through a search for each entry (contacts, one-off blocks).
  void add_node_block(size_t i, size_t j, const Matrix3d& m) {
    for_each_generalized(i, j, m, [&](int r, int c, double v) { add(r, c, v); });
  }

  /// The same through the precomputed slots of element e's path positions (a, b): no search,
  /// and no basis products for free nodes.
  void add_pair_block(size_t e, size_t a, size_t b, const Matrix3d& m) {
    const uint32_t begin = model.path_begin[e], count = model.path_begin[e + 1] - begin;
    const size_t i = static_cast<size_t>(model.path_nodes[begin + a]);
    const size_t j = static_cast<size_t>(model.path_nodes[begin + b]);
    const int32_t* slot = slots.data() + pair_slot[pair_base[e] + a * count + b];
    double* values = hessian.valuePtr();
    if (identity[i] && identity[j]) {  // free nodes: weight 1, identity basis, 3 x 3 entries
      for (Index r = 0; r < 3; ++r)
        for (Index c = 0; c < 3; ++c, ++slot)
          if (*slot >= 0) values[*slot] += m(r, c);
      return;
    }
    for_each_generalized(i, j, m, [&](int, int, double v) {
      if (*slot >= 0) values[*slot] += v;
      ++slot;
    });
  }

  static Matrix3d projector(const Vector3d& u) { return Matrix3d::Identity() - u * u.transpose(); }

  void assemble_element(size_t e) {
    const uint32_t begin = model.path_begin[e], end = model.path_begin[e + 1];
    const size_t count = end - begin;
    for (size_t k = 0; k < count; ++k) grad[k].setZero();
    for (uint32_t p = begin; p + 1 < end; ++p) {
      grad[p - begin] -= ws.seg[p].dir_a;
      grad[p + 1 - begin] -= ws.seg[p].dir_b;
    }
    const double k_mat = full ? ws.tangent[e] : std::max(ws.tangent[e], 0.0);
    if (k_mat != 0)
      for (size_t a = 0; a < count; ++a)
        for (size_t b = 0; b < count; ++b)
          add_pair_block(e, a, b, k_mat * grad[a] * grad[b].transpose());
    const double t = ws.tension[e];
    if (t == 0 || (t < 0 && !full)) return;  // slack, or a strut in compression: dropped
    for (uint32_t p = begin; p + 1 < end; ++p) {
      const SegmentGeometry& g = ws.seg[p];
      const size_t a = p - begin, b = p + 1 - begin;  // path positions
      Matrix3d aa, bb, ab;
      if (exact && (cylinder_length_hessian(g, aa, bb, ab) ||  // tangent points free
                    sphere_length_hessian(g, ws.x.col(model.path_nodes[p]),
                                          ws.x.col(model.path_nodes[p + 1]), aa, bb, ab))) {
        add_pair_block(e, a, a, t * aa);
        add_pair_block(e, b, b, t * bb);
        add_pair_block(e, a, b, t * ab);
        add_pair_block(e, b, a, t * ab.transpose());
      } else if (g.wrapped) {  // the PSD model, or several surfaces: tangent points held
        if (g.straight_a > 0) add_pair_block(e, a, a, t / g.straight_a * projector(g.dir_a));
        if (g.straight_b > 0) add_pair_block(e, b, b, t / g.straight_b * projector(g.dir_b));
      } else if (g.length > 0) {
        const Matrix3d k = t / g.length * projector(g.dir_a);
        add_pair_block(e, a, a, k);
        add_pair_block(e, b, b, k);
        add_pair_block(e, a, b, -k);
        add_pair_block(e, b, a, -k);
      }
    }
  }

  /// Active contacts: a stiff normal spring keeps the step on the surface's tangent plane.
  void assemble_contacts(double penalty) {
    for (size_t c = 0; c < model.contacts.size(); ++c) {
      if (!ws.contact_active[c]) continue;
      const size_t node = static_cast<size_t>(model.contacts[c].node);
      const Vector3d& n = ws.contact_normal[c];
      // The force N pressing the node on a convex surface softens the directions along it
      // by N / d (the curvature of the constraint): without it the steps converge linearly.
      Matrix3d k = penalty * n * n.transpose();
      // (Not in the stability check's full Hessian: stability.hpp says why.)
      if (exact && !full) k -= ws.contact_force[c] * contact_curvature(model, ws, c);
      add_node_block(node, node, k);
    }
  }

  void assemble() {
    std::fill(hessian.valuePtr(), hessian.valuePtr() + hessian.nonZeros(), 0.0);
    for (size_t e = 0; e < model.elements(); ++e) assemble_element(e);
    double max_diag = 0;
    for (double* d : diag) max_diag = std::max(max_diag, *d);
    contact_penalty = 1e4 * (max_diag + 1);
    assemble_contacts(contact_penalty);
    if (holding) hold_idle_rows(max_diag);
    for (size_t i = 0; i < diag.size(); ++i) diag0[col(i)] = *diag[i];
  }

  /// In an iteration's step, a coordinate with a zero diagonal and no force on it (a node
  /// whose strands are all slack now: its row is zero) is held: its diagonal gets `hold`.
  /// Left at zero, the exact Hessian would be singular there, and every iteration would
  /// fall back to the damped PSD model (linear convergence where wraps and contacts curve the
  /// paths). It does not move either way: no force acts on it. (A zero diagonal beside
  /// non-zero entries of its row is indefinite: holding it only makes the step's matrix more
  /// definite, and the line search still decides.)
  void hold_idle_rows(double hold) {
    if (hold <= 0) return;
    for (size_t i = 0; i < perm.size(); ++i) {  // i: dof; perm[i]: its row in `hessian`
      double* d = diag[static_cast<size_t>(perm[i])];
      if (*d == 0 && ws.gen_force[col(i)] == 0) *d = hold;
    }
  }

  // ---- one iteration ----------------------------------------------------------------------
  /// The exact Hessian when it is positive definite at the current damping; else the PSD
  /// model (curvature terms of wraps and contacts left out), damped as needed. Raising one
  /// damping for all coordinates until an indefinite part (a node pressed on a convex surface
  /// with nothing holding it along it) turns definite would damp every other part of the
  /// model as much: the rest of it would crawl (or stall) instead of converging.
  bool factorize_step() {
    if (exact && factorize_at(mu)) return true;
    if (exact) {
      exact = false;
      assemble();
      exact = true;
    }
    return factorize_damped();
  }

  /// Factorizes H + mu D (D = max(diag, floor)); whether it is numerically positive definite.
  bool factorize_at(double damping) {
    const double max_diag = diag0.size() > 0 ? diag0.maxCoeff() : 0;
    const double floor = max_diag > 0 ? 1e-6 * max_diag : 1.0;
    for (size_t i = 0; i < diag.size(); ++i)
      *diag[i] = diag0[col(i)] + damping * std::max(diag0[col(i)], floor);
    return factor.factorize(hessian) &&
           (diag.empty() || factor.min_pivot() > 1e-14 * std::max(factor.max_abs_pivot(), 1e-300));
  }

  bool factorize_damped() {
    for (int attempt = 0; attempt < 40; ++attempt) {
      if (factorize_at(mu)) return true;
      mu = std::max(mu * 10, 1e-6);
    }
    return false;
  }

  void solve_step() {
    for (size_t i = 0; i < perm.size(); ++i) rhs[perm[i]] = ws.gen_force[col(i)];
    factor.solve_in_place(rhs);
    for (size_t i = 0; i < perm.size(); ++i) step[col(i)] = rhs[perm[i]];
  }

  /// Backtracking on the energy; returns the accepted step fraction (0 when none decreased it).
  /// Each candidate is evaluated whole (forces too) in `trial`, so an accepted one is swapped
  /// in without evaluating it again.
  double line_search() {
    const double e0 = ws.energy, slope = ws.gen_force.dot(step);
    double work = 1;
    for (size_t e = 0; e < model.elements(); ++e) work += std::abs(ws.tension[e]) * ws.length[e];
    const double noise = 1e-12 * (std::abs(e0) + work);
    // A step that puts an end of a wrapped segment inside its surface is cut back: there the
    // wrap is dropped (S7010), and a large step could settle on that artefact rather than on
    // the equilibrium over the surface that relax, with its small steps, finds.
    const int inside = model.wraps.empty() ? 0 : wrap_ends_inside(model, ws.x);
    double alpha = 1;
    for (int k = 0; k < 40; ++k, alpha *= 0.5) {
      trial.q = ws.q + alpha * step;
      project_contacts(model, trial.q, trial.x, &ws.contact_active);
      evaluate(model, trial);
      if (k < 30 && !model.wraps.empty() && wrap_ends_inside(model, trial.x) > inside) continue;
      const double e = trial.energy;
      if (e <= e0 - 1e-4 * alpha * slope || std::abs(e - e0) <= noise) return alpha;
    }
    return 0;
  }

  /// N: what a residual can no longer resolve: 100x the tolerance, or 1e-11 of the largest
  /// tension or load (sums of forces of that size round at ~1e-16 each, times many nodes).
  double rounding_floor() const {
    double scale = 0;
    for (size_t e = 0; e < model.elements(); ++e) scale = std::max(scale, std::abs(ws.tension[e]));
    scale = std::max(scale, model.load.cwiseAbs().maxCoeff());
    return std::max(100 * options.tolerance, 1e-11 * scale);
  }

  bool finite_state() const { return ws.q.allFinite() && ws.gen_force.allFinite(); }

  bool iterate() {
    if (done) return false;
    residual = max_residual(model, ws);
    if (!finite_state() || !std::isfinite(residual.value)) return finish(Status::non_finite);
    if (residual.value < options.tolerance) return finish(Status::converged);
    if (within_floor()) return finish(Status::converged);
    if (iterations >= cap) return finish(Status::max_iterations);
    best_residual = std::min(best_residual, residual.value);
    if (residual.value < 0.5 * progress_residual) {  // progress: halved since the last mark
      progress_residual = residual.value;
      best_iteration = iterations;
    } else if (iterations - best_iteration >= kStall && best_residual < rounding_floor()) {
      // No progress at a residual that doubles barely resolve: stop early, not converged.
      stalled = true;
      return finish(Status::max_iterations);
    } else if (iterations - best_iteration >= kStallFar) {
      // No halving in kStallFar iterations at any level: the cap would not change the end
      // (a 1e5-node chain falling slack took 80 s to reach it); the next strategy may.
      stalled_far = true;
      return finish(Status::max_iterations);
    }
    ++iterations;
    holding = true;  // an iteration's step holds idle coordinates; the final checks do not
    assemble();
    const bool factorized = factorize_step();
    holding = false;
    if (!factorized) return finish(Status::diverged);
    solve_step();
    const double alpha = line_search();
    if (alpha == 0) {
      mu = std::max(mu * 10, 1e-6);
      return true;
    }
    swap_states(ws, trial);

    mu = alpha == 1 ? (mu < 1e-9 ? 0 : mu * 0.3) : std::max(mu * 4, 1e-6);
    return true;
  }

  /// The residual is within the rounding floor at every node (floor.hpp). Then, once, the
  /// tensions are corrected by the step the positions cannot take (correct_tensions); if that
  /// brings the residual below the tolerance, it is an ordinary convergence, else the solve
  /// stops at the floor (reported: SolveReport::floor).
  bool within_floor() {
    compute_floor(model, ws, rounding);
    if (check_floor(model, ws, rounding).ratio > 1) return false;
    if (!corrected) {
      corrected = true;
      correct_tensions();
      residual = max_residual(model, ws);
      if (residual.value < options.tolerance) return true;
      compute_floor(model, ws, rounding);
    }
    const FloorCheck check = check_floor(model, ws, rounding);
    if (check.ratio > 1) return false;
    at_floor = check;
    return true;
  }

  /// Node moves J dq of the Newton step `step` (dof-ordered), mm.
  void node_moves() {
    for (size_t i = 0; i < model.nodes(); ++i) {
      Vector3d d = Vector3d::Zero();
      for (size_t k = 0; k < 2; ++k) {
        const auto p = static_cast<size_t>(model.source[i][k]);
        if (model.weight[i][k] == 0 || model.dof_offset[p] < 0) continue;
        for (uint8_t j = 0; j < model.dof_count[p]; ++j)
          d += model.weight[i][k] * step[model.dof_offset[p] + j] * model.basis[p].col(j);
      }
      move.col(col(i)) = d;
    }
  }

  /// Where a Newton step changes the strands' lengths by less than their rounding, the
  /// tension change it implies, k_e g_e . J dq, is not below what tensions resolve: applies
  /// it at the fixed geometry and keeps it while the residual falls (up to 3 refinements).
  /// This is how stiff strands (a 1e30 Pa modulus: strains of 1e-23; a near-inextensible
  /// hanging chain) reach the tensions of statics. Each tension stays within what its law
  /// gives at the rounded length (the independent check's allowance); nothing changes when a
  /// length would really change or a tension-only law would go negative.
  void correct_tensions() {
    original_tension = ws.tension;
    for (int pass = 0; pass < 3; ++pass) {
      assemble();
      if (!factorize_damped()) return;
      solve_step();
      node_moves();
      const double before = residual.value;
      saved_tension = ws.tension;
      for (size_t e = 0; e < model.elements(); ++e) {
        const uint32_t begin = model.path_begin[e], end = model.path_begin[e + 1];
        double dl = 0;  // mm: g_e . J dq
        for (uint32_t p = begin; p + 1 < end; ++p)
          dl -= ws.seg[p].dir_a.dot(move.col(col(model.path_nodes[p]))) +
                ws.seg[p].dir_b.dot(move.col(col(model.path_nodes[p + 1])));
        const double k = std::max(ws.tangent[e], 0.0);
        const double t = ws.tension[e] + k * dl;
        const double allowed = k * length_rounding(model, ws, e) + kFloorUlps * std::abs(t);
        if ((t < 0 && !model.compresses[e]) || std::abs(t - original_tension[e]) > allowed)
          return restore_tensions();
        ws.tension[e] = t;
      }
      forces_from_tensions(model, ws);
      residual = max_residual(model, ws);
      if (!(residual.value < before)) return restore_tensions();
    }
  }

  void restore_tensions() {
    ws.tension = saved_tension;
    forces_from_tensions(model, ws);
    residual = max_residual(model, ws);
  }

  bool finish(Status s) {
    status = s;
    done = true;
    return false;
  }

  /// At equilibrium, a (near) zero pivot of the undamped model Hessian is a free direction.
  /// Nodes that carry no force are held first (their rows are zero: any position near theirs
  /// is an equilibrium with the same tensions) and listed in the report instead. A tiny shift
  /// keeps the factorization going past an exactly zero pivot.
  void check_mechanism(SolveReport& report) {
    if (model.dof == 0) return;
    exact = false;
    assemble();
    const double max_diag = std::max(diag0.maxCoeff(), 1e-300);
    for (size_t i = 0; i < diag.size(); ++i) *diag[i] = diag0[col(i)] + 1e-13 * max_diag;
    hold_unloaded(report, max_diag);
    bool ok = factor.factorize(hessian);
    if (!ok && factor.backend() == SparseFactor::Backend::supernodal) {
      // LL^T stops at a pivot <= 0 (a singular matrix, by rounding): LDL^T shows it.
      factor.fall_back_to_simplicial(hessian);
      ok = factor.factorize(hessian);
    }
    Index k = 0;
    const double d_min = factor.min_pivot(&k), d_max = std::max(factor.max_abs_pivot(), 1e-300);
    if (ok && d_min > 1e-9 * d_max) return;
    if (ok && stiff_along_null(k, 1e-13 * max_diag)) return;
    report_mechanism(report, k);
    report.detail = fmt::format("the stiffness is singular at equilibrium (pivot {:.3g} of {:.3g})",
                                d_min, d_max);
  }

  /// A small pivot relative to the largest one is only a candidate: with stiffnesses 1e23
  /// apart (a 1e30 Pa strand beside a 6 N tension's T / l), the softer direction is real but
  /// below the largest pivot's rounding. The candidate z (L^T z = e_k) is a mechanism when the
  /// stiffness along it, z^T H z (H without the shift), is zero against the stiffnesses it
  /// involves, |z|^T |H| |z|; true (not a mechanism) when it is clearly not.
  bool stiff_along_null(Index k, double shift) {
    Eigen::VectorXd z = Eigen::VectorXd::Zero(model.dof);
    z[k] = 1;
    factor.solve_lt_in_place(z);
    double along = 0, scale = 0;
    for (Index c = 0; c < hessian.outerSize(); ++c)
      for (Sparse::InnerIterator it(hessian, c); it; ++it) {
        const Index r = it.row();
        const double h = r == c ? it.value() - shift : it.value();
        const double twice = r == c ? 1 : 2;
        along += twice * h * z[r] * z[c];
        scale += twice * std::abs(h * z[r] * z[c]);
      }
    // The penalties' share taken out of the scale, its rounding (~1e-16 of it) is not.
    return along > 1e-9 * (scale - contact_scale_excess(z)) + 1e-12 * scale;
  }

  /// What the contact penalties K n n^T add to the entrywise scale above beyond their own
  /// stiffness along z, K (n . z)^2. Entrywise, a penalty counts K (sum |n_i z_i|)^2, which
  /// for a node sliding along its surface (n . z = 0) is as large as the penalty itself and
  /// would drown the real stiffness of the sliding (T / l of its strands) — a false mechanism.
  double contact_scale_excess(const Eigen::VectorXd& z) const {
    double excess = 0;
    for (size_t c = 0; c < model.contacts.size(); ++c) {
      if (!ws.contact_active[c]) continue;
      const size_t node = static_cast<size_t>(model.contacts[c].node);
      const Vector3d& n = ws.contact_normal[c];
      double own = 0, entrywise = 0;
      for_each_generalized(node, node, contact_penalty * n * n.transpose(),
                           [&](int r, int c2, double v) {
                             const int pr = perm[static_cast<size_t>(r)];
                             const int pc = perm[static_cast<size_t>(c2)];
                             if (pr > pc) return;
                             const double twice = pr == pc ? 1 : 2;
                             own += twice * v * z[pr] * z[pc];
                             entrywise += twice * std::abs(v * z[pr] * z[pc]);
                           });
      excess += entrywise - std::abs(own);
    }
    return excess;
  }

  /// Marks the unloaded nodes (|T| <= tolerance in all their elements), lists them in the
  /// report and pins their coordinates with a unit-relative stiffness.
  void hold_unloaded(SolveReport& report, double max_diag) {
    if (find_unloaded(model, incidence, ws, options.tolerance, unloaded) == 0) return;
    for (size_t i = 0; i < model.nodes(); ++i) {
      if (!unloaded[i]) continue;
      report.unloaded.push_back(ir::NodeId(static_cast<int32_t>(i)));
      for (uint8_t j = 0; j < model.dof_count[i]; ++j)
        *diag[static_cast<size_t>(perm[static_cast<size_t>(model.dof_offset[i] + j)])] += max_diag;
    }
  }

  /// The null vector z solves L^T z = e_k (then H z = L D e_k ~ 0): its largest node part,
  /// as (node, unit direction).
  std::pair<int32_t, Vector3d> null_direction(Index k) {
    Eigen::VectorXd z = Eigen::VectorXd::Zero(model.dof);
    z[k] = 1;
    factor.solve_lt_in_place(z);
    double best = -1;
    std::pair<int32_t, Vector3d> out{-1, Vector3d::Zero()};
    for (size_t i = 0; i < model.nodes(); ++i) {
      if (model.dof_offset[i] < 0) continue;
      Vector3d v = Vector3d::Zero();
      for (uint8_t j = 0; j < model.dof_count[i]; ++j)
        v += z[perm[static_cast<size_t>(model.dof_offset[i] + j)]] * model.basis[i].col(j);
      if (v.norm() > best) {
        best = v.norm();
        out = {static_cast<int32_t>(i), v.normalized()};
      }
    }
    return out;
  }

  void report_mechanism(SolveReport& report, Index k) {
    const auto [node, u] = null_direction(k);
    if (node >= 0) report.worst_node = ir::NodeId(node);
    report.free_direction = {u.x(), u.y(), u.z()};
    report.status = Status::mechanism;
  }

  /// Stopped within the rounding floor, above the tolerance: converged as far as doubles can
  /// tell; the report keeps the residual and says what the floor was.
  void report_floor(SolveReport& report) {
    report.floor = at_floor.at_node;
    report.worst_node = ir::NodeId(at_floor.node);
    report.detail = fmt::format(
        "the tolerance {:.3g} N is below the rounding floor of the forces that meet at that node "
        "({:.3g} N): stopped at a residual of {:.3g} N, within it at every node",
        options.tolerance, at_floor.at_node, residual.value);
  }

  /// Stopped at the cap: when the node with the largest residual has no stiffness along the
  /// force on it (K being PSD, a zero u^T K u means nothing couples to u either), its load has
  /// nothing to balance it; say so and give the direction.
  void explain_cap(SolveReport& report) {
    if (residual.node < 0) return;
    const auto node = static_cast<size_t>(residual.node);
    const int offset = model.dof_offset[node];
    const uint8_t count = model.dof_count[node];
    if (offset < 0 || count == 0) return;
    assemble();
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (uint8_t a = 0; a < count; ++a) f[a] = ws.gen_force[offset + a];
    if (f.squaredNorm() == 0) return;
    double ufu = 0;
    for (uint8_t a = 0; a < count; ++a)
      for (uint8_t b = 0; b < count; ++b) {
        const int ra = perm[static_cast<size_t>(offset + a)],
                  rb = perm[static_cast<size_t>(offset + b)];
        ufu += f[a] * f[b] * hessian.coeff(std::min(ra, rb), std::max(ra, rb));
      }
    const double max_diag = std::max(diag0.maxCoeff(), 1e-300);
    if (ufu > 1e-12 * max_diag * f.squaredNorm()) return;
    Vector3d u = Vector3d::Zero();
    for (uint8_t a = 0; a < count; ++a) u += f[a] * model.basis[node].col(a);
    u.normalize();
    report.free_direction = {u.x(), u.y(), u.z()};
    report.detail += fmt::format(
        "; nothing holds that node along ({:.3g}, {:.3g}, {:.3g}), the direction of the force on "
        "it: no equilibrium can balance it there",
        u.x(), u.y(), u.z());
  }

  /// Why the solve stopped short of the cap, or that it reached it.
  std::string cap_detail() const {
    if (stalled)
      return fmt::format(
          "stalled: the residual ({:.3g} N at best) did not halve in {} iterations (rounding "
          "floor above the tolerance {:.3g} N)",
          best_residual, kStall, options.tolerance);
    if (stalled_far)
      return fmt::format("stalled: the residual ({:.3g} N at best) did not halve in {} iterations",
                         best_residual, kStallFar);
    return fmt::format("stopped after {} iterations, residual {:.3g} N", iterations,
                       residual.value);
  }

  SolveReport run() {
    while (iterate()) {
    }
    SolveReport report;
    report.solver = SolverKind::newton;
    report.status = status;
    report.iterations = iterations;
    report.residual = std::isfinite(residual.value) ? residual.value : 0;
    if (residual.node >= 0) report.worst_node = ir::NodeId(residual.node);
    switch (status) {
      case Status::converged:
        if (at_floor.node >= 0) report_floor(report);
        check_mechanism(report);
        break;
      case Status::max_iterations:
        report.detail = cap_detail();
        if (!stalled) explain_cap(report);
        break;
      case Status::diverged:
        report.detail = "the damped stiffness could not be factorized";
        break;
      default:
        report.detail = "a position or force became NaN or infinite";
        break;
    }
    return report;
  }
};

NewtonSolver::NewtonSolver(const Model& model, const SolverOptions& options,
                           std::shared_ptr<const NewtonSetup> setup)
    : impl_(std::make_unique<Impl>(model, options, std::move(setup))) {}
NewtonSolver::~NewtonSolver() = default;
Workspace& NewtonSolver::workspace() { return impl_->ws; }
Workspace& NewtonSolver::scratch() { return impl_->trial; }
void NewtonSolver::restart(const Eigen::VectorXd& q) { impl_->restart(q); }
void NewtonSolver::refresh() { impl_->refresh(); }
bool NewtonSolver::iterate() { return impl_->iterate(); }
SolveReport NewtonSolver::run() { return impl_->run(); }
void NewtonSolver::check_mechanism_at(const Eigen::VectorXd& q, SolveReport& report) {
  impl_->restart(q);
  SolveReport scratch;
  impl_->check_mechanism(scratch);
  if (scratch.status != Status::mechanism) return;
  report.status = Status::mechanism;
  report.worst_node = scratch.worst_node;
  report.free_direction = scratch.free_direction;
  report.detail = scratch.detail;
}
const Eigen::SparseMatrix<double>& NewtonSolver::full_hessian_at(const Eigen::VectorXd& q) {
  Impl& s = *impl_;
  s.restart(q);
  s.full = true;
  s.assemble();
  s.full = false;
  return s.hessian;
}
const std::vector<int>& NewtonSolver::permutation() const { return impl_->perm; }
Eigen::MatrixXd NewtonSolver::hessian(bool exact) {
  Impl& s = *impl_;
  const bool was = s.exact;
  s.exact = exact;
  s.assemble();
  s.exact = was;
  const Eigen::MatrixXd upper(s.hessian);  // permuted rows and columns, upper triangle
  Eigen::MatrixXd h(s.model.dof, s.model.dof);
  for (Eigen::Index r = 0; r < s.model.dof; ++r)
    for (Eigen::Index c = 0; c < s.model.dof; ++c) {
      const int pr = s.perm[static_cast<size_t>(r)], pc = s.perm[static_cast<size_t>(c)];
      h(r, c) = pr <= pc ? upper(pr, pc) : upper(pc, pr);
    }
  return h;
}

}  // namespace sinew::runtime
