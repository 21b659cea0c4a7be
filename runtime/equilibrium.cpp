#include "runtime/equilibrium.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "runtime/floor.hpp"
#include "runtime/laws.hpp"

namespace sinew::runtime {
namespace {

using Eigen::Index;

Index col(int32_t i) { return static_cast<Index>(i); }

/// N: how far element e's law moves within the rounding of its length, either side: |dT/dl|
/// times it, or more where the law has a kink there (a tension-only strand one rounding
/// short of its rest length is slack, one rounding longer taut: near-rigid, by EA / L0 dl).
double law_rounding(const Model& model, const Workspace& fresh, size_t e) {
  const double dl = length_rounding(model, fresh, e), l = fresh.length[e], t = fresh.tension[e];
  const PackedLaw& law = model.laws[e];
  const std::span<const std::array<double, 2>> table{model.table_points.data() + law.table_begin,
                                                     law.table_end - law.table_begin};
  return std::max({std::abs(fresh.tangent[e]) * dl,
                   std::abs(law_eval(law, l + dl, table).tension - t),
                   std::abs(law_eval(law, l - dl, table).tension - t)});
}

/// 2. Every reported tension is its law's at the reported length, within what positions
/// resolve. `fresh` holds the laws' tensions at the final positions.
bool laws_hold(const Model& model, const Workspace& fresh, const Workspace& solved,
               double tolerance, EquilibriumCheck& out) {
  for (size_t e = 0; e < model.elements(); ++e) {
    const double law = fresh.tension[e], reported = solved.tension[e];
    const double allowed = tolerance + kFloorUlps * (std::abs(law) + std::abs(reported)) +
                           law_rounding(model, fresh, e);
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

/// N, per node (used at primary nodes): the largest force that meets there: the tensions of
/// the elements whose paths pass it (directly or through a node it carries), its loads and
/// its contact forces.
std::vector<double> forces_at(const Model& model, const Workspace& ws) {
  std::vector<double> scale(model.nodes(), 0.0);
  auto add = [&](size_t j, double f) {
    for (size_t k = 0; k < 2; ++k) {
      const int32_t s = model.source[j][k];
      if (model.weight[j][k] != 0 && s >= 0)
        scale[static_cast<size_t>(s)] = std::max(scale[static_cast<size_t>(s)], f);
    }
  };
  for (size_t j = 0; j < model.nodes(); ++j)
    add(j, model.load.col(col(static_cast<int32_t>(j))).norm());
  for (size_t e = 0; e < model.elements(); ++e)
    for (uint32_t p = model.path_begin[e]; p < model.path_begin[e + 1]; ++p)
      add(static_cast<size_t>(model.path_nodes[p]), std::abs(ws.tension[e]));
  for (size_t c = 0; c < model.contacts.size(); ++c)
    if (ws.contact_active[c])
      add(static_cast<size_t>(model.contacts[c].node), std::abs(ws.contact_force[c]));
  return scale;
}

/// A node whose residual is above the tolerance and the rounding of its statics, and is not
/// within a floor with the laws' rounding that is far below the forces that meet there
/// (kLawFloorRelative): the largest such residual, or node -1 when there is none.
struct CoarseNode {
  int32_t node = -1;
  double residual = 0;  ///< N
  double floor = 0;     ///< N: the floor with the laws' rounding along it
  double force = 0;     ///< N: the largest force that meets there
};
CoarseNode coarse_node(const Model& model, const Workspace& ws, const RoundingFloor& statics,
                       const RoundingFloor& laws, double tolerance) {
  const std::vector<double> force = forces_at(model, ws);
  CoarseNode out;
  for (size_t i = 0; i < model.nodes(); ++i) {
    const NodeFloor at = floor_at(model, ws, statics, i);
    if (at.residual < tolerance || at.residual <= at.at) continue;
    const double law = floor_at(model, ws, laws, i).at;
    if (at.residual <= law && law <= kLawFloorRelative * force[i]) continue;
    if (out.node < 0 || at.residual > out.residual)
      out = {static_cast<int32_t>(i), at.residual, law, force[i]};
  }
  return out;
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
  RoundingFloor statics, laws;
  init_floor(model, statics);
  compute_floor(model, fresh, statics, /*with_stiffness=*/false);
  const FloorCheck at = check_floor(model, fresh, statics);
  if (at.ratio <= 1) {
    out.ok = true;
    out.floor = at.at_node;
    out.node = at.node;
    return out;
  }
  // The reported tensions are their laws' at positions that round: each is uncertain by
  // |dT/dl| times its length's rounding (check 2 allowed that much), and their statics by
  // the same through the sums. Within that floor, and where it is far below the forces (a
  // near-rigid element's floor is not: then stiff-limit must resolve its tension), the result
  // is as balanced as doubles can say: accepted, with the floor reported (S7005). "Far below"
  // is judged at every node whose residual needs that floor, against the forces that meet
  // there: a residual the size of the load beside a near-rigid element is never accepted.
  init_floor(model, laws);
  compute_floor(model, fresh, laws, /*with_stiffness=*/true);
  const CoarseNode coarse = coarse_node(model, fresh, statics, laws, tolerance);
  if (coarse.node < 0) {
    const FloorCheck through_laws = check_floor(model, fresh, laws);
    out.ok = true;
    out.through_laws = true;
    out.floor = through_laws.at_node;
    out.node = through_laws.node;
    return out;
  }
  if (coarse.residual <= coarse.floor) {
    out.node = coarse.node;
    out.failure = EquilibriumCheck::Failure::statics;
    out.why = fmt::format(
        "the forces recomputed from the final positions leave {:.6g} N at that node, where "
        "forces up to {:.6g} N meet: within the rounding of the laws there ({:.3g} N: the "
        "stiffness of a near-rigid element times the rounding of its length), but that is not "
        "below {:.0e} of those forces, so the tensions are not resolved",
        coarse.residual, coarse.force, coarse.floor, kLawFloorRelative);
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
