#include "runtime/stability.hpp"

#include <fmt/format.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "runtime/solvers.hpp"
#include "runtime/unloaded.hpp"

namespace sinew::runtime {
namespace {

using Eigen::Index;
using Eigen::Vector3d;
using Sparse = Eigen::SparseMatrix<double>;
using Ldlt = Eigen::SimplicialLDLT<Sparse, Eigen::Upper, Eigen::NaturalOrdering<int>>;

/// The diagonal of `upper` shifted by `shift` everywhere and by `hold` on the coordinates of
/// the nodes that carry no force (their rows are zero: any position near theirs will do).
void shift_diagonal(const Model& model, const std::vector<int>& perm,
                    const std::vector<uint8_t>& unloaded, double shift, double hold,
                    Sparse& upper) {
  for (Index c = 0; c < upper.cols(); ++c) upper.coeffRef(c, c) += shift;
  for (size_t i = 0; i < model.nodes(); ++i) {
    if (!unloaded[i] || model.dof_offset[i] < 0) continue;
    for (uint8_t j = 0; j < model.dof_count[i]; ++j) {
      const Index r = perm[static_cast<size_t>(model.dof_offset[i] + j)];
      upper.coeffRef(r, r) += hold;
    }
  }
}

/// z^T H z and z^T |H| z over the upper triangle `upper` of a symmetric H.
std::pair<double, double> along(const Sparse& upper, const Eigen::VectorXd& z) {
  double value = 0, scale = 0;
  for (Index c = 0; c < upper.outerSize(); ++c)
    for (Sparse::InnerIterator it(upper, c); it; ++it) {
      const double twice = it.row() == c ? 1 : 2;
      value += twice * it.value() * z[it.row()] * z[c];
      scale += twice * std::abs(it.value() * z[it.row()] * z[c]);
    }
  return {value, scale};
}

/// The node that moves most along z (permuted coordinates), and its unit direction.
std::pair<int32_t, Vector3d> largest_node_part(const Model& model, const std::vector<int>& perm,
                                               const Eigen::VectorXd& z) {
  double best = -1;
  std::pair<int32_t, Vector3d> out{-1, Vector3d::Zero()};
  for (size_t i = 0; i < model.nodes(); ++i) {
    if (model.dof_offset[i] < 0) continue;
    Vector3d v = Vector3d::Zero();
    for (uint8_t j = 0; j < model.dof_count[i]; ++j)
      v += z[perm[static_cast<size_t>(model.dof_offset[i] + j)]] * model.basis[i].col(j);
    if (v.norm() > best) out = {static_cast<int32_t>(i), v.normalized()}, best = v.norm();
  }
  return out;
}

/// The pivots below zero, most negative first; at most `count`.
std::vector<Index> negative_pivots(const Eigen::VectorXd& d, size_t count) {
  std::vector<Index> k;
  for (Index i = 0; i < d.size(); ++i)
    if (d[i] < 0) k.push_back(i);
  std::sort(k.begin(), k.end(), [&](Index a, Index b) { return d[a] < d[b]; });
  if (k.size() > count) k.resize(count);
  return k;
}

void report_unstable(const Model& model, const std::vector<int>& perm, const Eigen::VectorXd& z,
                     double stiffness, SolveReport& report) {
  const auto [node, u] = largest_node_part(model, perm, z);
  if (node >= 0) report.worst_node = ir::NodeId(node);
  report.free_direction = {u.x(), u.y(), u.z()};
  report.status = Status::unstable;
  report.unloaded.clear();
  report.detail = fmt::format(
      "the stiffness along that displacement is {:.3g} N/mm (the full Hessian of the energy, with "
      "the geometric stiffness T / l of struts in compression, is indefinite there)",
      stiffness);
}

}  // namespace

void check_stability(const Model& model, const Workspace& ws, double zero_tension,
                     SolveReport& report) {
  if (!report.converged() || model.dof == 0) return;
  SolverOptions options;
  options.tolerance = zero_tension;
  options.factorization = Factorization::simplicial;  // only its pattern and ordering are used
  NewtonSolver newton(model, options);
  const Sparse& h = newton.full_hessian_at(ws.q);
  const std::vector<int>& perm = newton.permutation();
  std::vector<uint8_t> unloaded(model.nodes(), 0);
  find_unloaded(model, node_incidence(model), newton.workspace(), zero_tension, unloaded);
  double max_diag = 0;
  for (Index c = 0; c < h.cols(); ++c) max_diag = std::max(max_diag, std::abs(h.coeff(c, c)));
  if (max_diag == 0) return;
  Sparse shifted = h;  // a tiny shift keeps LDL^T going past an exactly zero pivot
  shift_diagonal(model, perm, unloaded, 1e-13 * max_diag, max_diag, shifted);
  Ldlt ldlt(shifted);
  if (ldlt.info() != Eigen::Success) return;
  const Eigen::VectorXd d = ldlt.vectorD();
  for (const Index k : negative_pivots(d, 8)) {
    Eigen::VectorXd z = Eigen::VectorXd::Zero(h.cols());
    z[k] = 1;
    ldlt.matrixU().solveInPlace(z);  // L^T z = e_k: z^T H z = D_k
    const auto [value, scale] = along(h, z);
    if (value >= -kUnstableRelative * scale) continue;
    // A neutral direction (a symmetry: a rope hung over a sphere from a point straight above
    // its centre can swing round the vertical) has a row of near-zeros, so the relative test
    // above reads its rounding (-1.7e-12 N/mm beside 13 N/mm) as a saddle: a negative
    // stiffness also has to exceed this floor of the model's stiffness scale.
    if (value / z.squaredNorm() > -kUnstableFloor * max_diag) continue;
    return report_unstable(model, perm, z, value / z.squaredNorm(), report);
  }
}

}  // namespace sinew::runtime
