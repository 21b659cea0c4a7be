#include "runtime/equilibrium.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "runtime/floor.hpp"

namespace sinew::runtime {
namespace {

using Eigen::Index;

Index col(int32_t i) { return static_cast<Index>(i); }

/// 2. Every reported tension is its law's at the reported length, within what positions
/// resolve. `fresh` holds the laws' tensions at the final positions.
bool laws_hold(const Model& model, const Workspace& fresh, const Workspace& solved,
               double tolerance, EquilibriumCheck& out) {
  for (size_t e = 0; e < model.elements(); ++e) {
    const double law = fresh.tension[e], reported = solved.tension[e];
    const double allowed = tolerance + kFloorUlps * (std::abs(law) + std::abs(reported)) +
                           std::abs(fresh.tangent[e]) * length_rounding(model, fresh, e);
    if (std::abs(law - reported) <= allowed) continue;
    out.node = model.path_nodes[model.path_begin[e]];
    out.element = static_cast<int32_t>(e);
    out.failure = EquilibriumCheck::Failure::law;
    out.why = fmt::format(
        "a tension of {:.6g} N in the element from that node where its law gives {:.6g} N at "
        "the final length ({:.6g} mm)",
        reported, law, fresh.length[e]);
    return false;
  }
  return true;
}

/// 3. No contact node inside its surface (beyond a nanometre and the coordinates' rounding).
/// Contacts on nodes the solvers do not move (grounded, held, insertions) are ignored by them
/// (docs/physics.md, "Known limits"), so here too: such a node may sit inside by design.
bool contacts_outside(const Model& model, const Workspace& fresh, EquilibriumCheck& out) {
  for (size_t c = 0; c < model.contacts.size(); ++c) {
    const int32_t node = model.contacts[c].node;
    const auto i = static_cast<size_t>(node);
    if (!model.is_primary[i] || model.dof_count[i] == 0) continue;
    const double gap = contact_gap(model, fresh, c);
    const double allowed = 1e-6 + 1e3 * kFloorUlps * fresh.x.col(col(node)).norm();
    if (gap >= -allowed) continue;
    out.node = node;
    out.failure = EquilibriumCheck::Failure::contact;
    out.why = fmt::format("the node is {:.3g} mm inside the surface it may not enter", -gap);
    return false;
  }
  return true;
}

/// N: the largest force that meets at primary node `node`: the tensions of the elements whose
/// paths pass it (directly or through a node it carries), its load and its contact forces.
double force_at(const Model& model, const Workspace& ws, int32_t node) {
  auto carried_by = [&](size_t j) {
    for (size_t k = 0; k < 2; ++k)
      if (model.weight[j][k] != 0 && model.source[j][k] == node) return true;
    return false;
  };
  double scale = 0;
  for (size_t j = 0; j < model.nodes(); ++j)
    if (carried_by(j)) scale = std::max(scale, model.load.col(col(static_cast<int32_t>(j))).norm());
  for (size_t e = 0; e < model.elements(); ++e)
    for (uint32_t p = model.path_begin[e]; p < model.path_begin[e + 1]; ++p)
      if (carried_by(static_cast<size_t>(model.path_nodes[p])))
        scale = std::max(scale, std::abs(ws.tension[e]));
  for (size_t c = 0; c < model.contacts.size(); ++c)
    if (ws.contact_active[c] && carried_by(static_cast<size_t>(model.contacts[c].node)))
      scale = std::max(scale, std::abs(ws.contact_force[c]));
  return scale;
}

}  // namespace

EquilibriumCheck check_equilibrium(const Model& model, const Workspace& solved, double tolerance,
                                   Workspace* scratch) {
  EquilibriumCheck out;
  Workspace own;
  if (!scratch) init_workspace(model, own);
  Workspace& fresh = scratch ? *scratch : own;
  fresh.q = solved.q;
  evaluate(model, fresh, /*with_energy=*/false);
  if (!fresh.q.allFinite() || !fresh.gen_force.allFinite()) {
    out.failure = EquilibriumCheck::Failure::non_finite;
    out.why = "a recomputed position or force is NaN or infinite";
    return out;
  }
  if (!laws_hold(model, fresh, solved, tolerance, out)) return out;
  if (!contacts_outside(model, fresh, out)) return out;
  // 1. Statics of the reported tensions at the final geometry.
  for (size_t e = 0; e < model.elements(); ++e) fresh.tension[e] = solved.tension[e];
  forces_from_tensions(model, fresh);
  const Residual r = max_residual(model, fresh);
  out.residual = r.value;
  out.node = r.node;
  if (r.value < tolerance) return out.ok = true, out;
  RoundingFloor floor;
  init_floor(model, floor);
  compute_floor(model, fresh, floor, /*with_stiffness=*/false);
  const FloorCheck at = check_floor(model, fresh, floor);
  if (at.ratio <= 1) {
    out.ok = true;
    out.floor = at.at_node;
    out.node = at.node;
    return out;
  }
  // The reported tensions are their laws' at positions that round: each is uncertain by
  // |dT/dl| times its length's rounding (check 2 allowed that much), and their statics by
  // the same through the sums. Within that floor, and where it is far below the forces (a
  // near-rigid bone's floor is not: then stiff-limit must resolve its tension), the result is
  // as balanced as doubles can say: accepted, with the floor reported (S7005). "Far below"
  // is judged at the node, against the forces that meet there.
  compute_floor(model, fresh, floor, /*with_stiffness=*/true);
  const FloorCheck through_laws = check_floor(model, fresh, floor);
  if (through_laws.ratio <= 1 &&
      through_laws.at_node <= kLawFloorRelative * force_at(model, fresh, through_laws.node)) {
    out.ok = true;
    out.through_laws = true;
    out.floor = through_laws.at_node;
    out.node = through_laws.node;
    return out;
  }
  out.failure = EquilibriumCheck::Failure::statics;
  out.why = fmt::format(
      "the forces recomputed from the final positions leave {:.6g} N (tolerance {:.3g} N; "
      "rounding of the statics there {:.3g} N)",
      r.value, tolerance, at.at_node);
  return out;
}

}  // namespace sinew::runtime
