// The paper's relaxation algorithm (see docs/physics.md). Per iteration: tensions from each
// law at the current state, forces accumulated at nodes, and every node moved by
//   dq = under_relaxation * f / k,   k = sum over its element ends of max(EA / l, dT/dl) + max(T,
//   0) / l_seg
// along the coordinates its kind allows (f is its generalized force), then pushed out of the
// surfaces it may not enter. Stops when every node's residual is below the threshold.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "runtime/solvers.hpp"
#include "runtime/unloaded.hpp"

namespace sinew::runtime {
namespace {

/// Node stiffness (N/mm) of every node, gathered on primaries in `primary` (n entries).
void node_stiffness(const Model& model, const Workspace& ws, std::vector<double>& node,
                    std::vector<double>& primary) {
  std::fill(node.begin(), node.end(), 0.0);
  std::fill(primary.begin(), primary.end(), 0.0);
  for (size_t e = 0; e < model.elements(); ++e) {
    const double l = std::max(ws.length[e], 1e-12);
    const double axial = std::max(model.nominal_ea[e] / l, ws.tangent[e]);
    const double t = std::max(ws.tension[e], 0.0);
    for (uint32_t p = model.path_begin[e]; p + 1 < model.path_begin[e + 1]; ++p) {
      const SegmentGeometry& g = ws.seg[p];
      node[static_cast<size_t>(model.path_nodes[p])] +=
          axial + (g.straight_a > 0 ? t / g.straight_a : 0);
      node[static_cast<size_t>(model.path_nodes[p + 1])] +=
          axial + (g.straight_b > 0 ? t / g.straight_b : 0);
    }
  }
  for (size_t i = 0; i < model.nodes(); ++i)
    for (size_t k = 0; k < 2; ++k)
      primary[static_cast<size_t>(model.source[i][k])] += model.weight[i][k] * node[i];
}

/// As newton does (S7004): nodes whose elements all carry no tension at the end. relax moves
/// nothing it has no stiffness for, so they are where they started; list them.
void list_unloaded(const Model& model, const Workspace& ws, const SolverOptions& options,
                   SolveReport& report) {
  const Incidence incidence = node_incidence(model);
  std::vector<uint8_t> unloaded(model.nodes(), 0);
  if (find_unloaded(model, incidence, ws, options.tolerance, unloaded) == 0) return;
  for (size_t i = 0; i < model.nodes(); ++i)
    if (unloaded[i]) report.unloaded.push_back(ir::NodeId(static_cast<int32_t>(i)));
}

}  // namespace

SolveReport relax(const Model& model, Workspace& ws, const SolverOptions& options) {
  SolveReport report;
  report.solver = SolverKind::relax;
  const int cap = options.max_iterations > 0 ? options.max_iterations : kRelaxDefaultCap;
  std::vector<double> node(model.nodes()), primary(model.nodes());
  Residual r;
  int it = 0;
  for (;; ++it) {
    evaluate(model, ws, /*with_energy=*/false);
    r = max_residual(model, ws);
    if (!ws.q.allFinite() || !std::isfinite(r.value)) {
      report.status = Status::non_finite;
      report.detail = "a position or force became NaN or infinite";
      break;
    }
    if (r.value < options.threshold) break;
    if (it >= cap) {
      report.status = Status::max_iterations;
      report.detail = fmt::format("stopped after {} iterations, residual {:.3g} N", it, r.value);
      break;
    }
    node_stiffness(model, ws, node, primary);
    for (size_t i = 0; i < model.nodes(); ++i) {
      const int32_t off = model.dof_offset[i];
      if (off < 0 || primary[i] <= 0) continue;  // no stiffness: the node cannot be moved
      for (uint8_t j = 0; j < model.dof_count[i]; ++j)
        ws.q[off + j] += options.under_relaxation * ws.gen_force[off + j] / primary[i];
    }
    project_contacts(model, ws.q, ws.x);
  }
  report.iterations = it;
  report.residual = std::isfinite(r.value) ? r.value : 0;
  if (r.node >= 0) report.worst_node = ir::NodeId(r.node);
  if (report.converged()) list_unloaded(model, ws, options, report);
  return report;
}

}  // namespace sinew::runtime
