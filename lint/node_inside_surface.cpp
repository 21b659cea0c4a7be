// W1007: a node that starts inside a surface it may not enter (a contact) or that an element
// at the node wraps over: the solver's first step throws it out, or the wrap has no tangent
// path. Distances use the start positions (mm); a surface's anchors are its centre and exempt.
#include <fmt/format.h>

#include <cmath>
#include <set>

#include "lint/rules.hpp"

namespace sinew::lint {
namespace {

ir::Vec3 sub(const ir::Vec3& a, const ir::Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot(const ir::Vec3& a, const ir::Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Signed distance in mm from `x` to the surface (negative inside), nullopt if undefined.
std::optional<double> signed_distance(const ir::Model& m, const ir::Surface& s, const ir::Vec3& x) {
  ir::Vec3 c = s.anchor_a ? m.node(*s.anchor_a).position : s.center;
  if (s.kind == ir::SurfaceKind::sphere) return distance(x, c) - s.radius;
  ir::Vec3 axis = s.axis;
  if (s.anchor_a && s.anchor_b) axis = sub(m.node(*s.anchor_b).position, c);
  double len = std::sqrt(dot(axis, axis));
  if (len <= 0) return std::nullopt;
  ir::Vec3 d = sub(x, c);
  double along = dot(d, axis) / len;
  double radial2 = dot(d, d) - along * along;
  return std::sqrt(std::max(0.0, radial2)) - s.radius;
}

}  // namespace

void check_nodes_inside_surfaces(Context& cx) {
  const ir::Model& m = cx.model();
  std::vector<std::set<size_t>> touching(m.nodes.size());  // node -> surfaces it meets
  for (size_t i = 0; i < m.nodes.size(); ++i)
    for (ir::SurfaceId s : m.nodes[i].contacts) touching[i].insert(s.index());
  for (const auto& e : m.elements)
    for (const auto& w : e.wraps)
      for (size_t k : {size_t{w.segment}, size_t{w.segment} + 1})
        if (k < e.path.size()) touching[e.path[k].index()].insert(w.surface.index());
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const ir::Node& n = m.nodes[i];
    for (size_t si : touching[i]) {
      if (si >= m.surfaces.size()) continue;
      const ir::Surface& s = m.surfaces[si];
      ir::NodeId id(static_cast<int32_t>(i));
      if (s.anchor_a == id || s.anchor_b == id) continue;
      auto d = signed_distance(m, s, n.position);
      if (!d || *d - n.radius >= -1e-9) continue;
      cx.report({.code = support::Code::lint_node_inside_surface,
                 .where = n.prov,
                 .message = fmt::format("node {} starts inside {} {}", quoted(n.name, i),
                                        ir::to_string(s.kind), quoted(s.name, si)),
                 .label = fmt::format("{:.4g} mm inside", -(*d - n.radius)),
                 .related = {{s.prov, "the surface"}},
                 .notes = {"a node may not enter a surface it touches: the solver would have "
                           "to push it out first"},
                 .help = "move the node outside the surface, or make the surface smaller"});
    }
  }
}

}  // namespace sinew::lint
