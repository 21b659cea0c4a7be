// W1007: a node that starts inside a surface it may not enter (a contact: by more than its
// radius) or that an element at the node wraps over (its centre deeper than the geometry's
// tolerance: an end on the surface starts the wrap there): the solver's first step throws it
// out, the contact of a node that does not move is ignored, or the wrap has no tangent path.
// Distances use the start positions (mm); a surface's anchors are its centre and exempt.
#include <fmt/format.h>

#include <cmath>
#include <set>

#include "geometry/wrap.hpp"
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

namespace {

/// A contact on a node that no solver moves (grounded, an insertion) is ignored by them.
bool moves(const ir::Node& n) {
  return n.kind != ir::NodeKind::grounded && n.kind != ir::NodeKind::insertion;
}

void report_contact(Context& cx, size_t i, size_t si, double depth) {
  const ir::Model& m = cx.model();
  const ir::Node& n = m.nodes[i];
  const ir::Surface& s = m.surfaces[si];
  const bool ignored = !moves(n);
  cx.report({.code = support::Code::lint_node_inside_surface,
             .where = n.prov,
             .message = fmt::format("node {} starts inside {} {}", quoted(n.name, i),
                                    ir::to_string(s.kind), quoted(s.name, si)),
             .label = fmt::format("{:.4g} mm inside", depth),
             .related = {{s.prov, "the surface"}},
             .notes = {ignored ? "the node does not move (it is grounded or an insertion): its "
                                 "contact with the surface is ignored by the solvers"
                               : "a node may not enter a surface it touches: the solver would "
                                 "have to push it out first"},
             .help = ignored ? "remove the contact, or move the node outside the surface"
                             : "move the node outside the surface, or make the surface smaller"});
}

void report_wrap_end(Context& cx, size_t i, size_t si, const std::string& strand, double depth) {
  const ir::Model& m = cx.model();
  const ir::Node& n = m.nodes[i];
  const ir::Surface& s = m.surfaces[si];
  cx.report({.code = support::Code::lint_node_inside_surface,
             .where = n.prov,
             .message = fmt::format("node {} starts inside {} {}, which `{}` wraps from it",
                                    quoted(n.name, i), ir::to_string(s.kind), quoted(s.name, si),
                                    strand),
             .label = fmt::format("{:.4g} mm inside", depth),
             .related = {{s.prov, "the surface"}},
             .notes = {"no path over a surface starts inside it: while the node is inside, the "
                       "segment is straight and the wrap ignored (S7010); a node on the surface "
                       "starts the wrap there"},
             .help = "move the node onto or outside the surface, or make the surface smaller"});
}

}  // namespace

void check_nodes_inside_surfaces(Context& cx) {
  const ir::Model& m = cx.model();
  // A contact keeps the node's radius (mm) off the surface; a wrap starts from the node's
  // centre, so an end counts as inside only deeper than the geometry's tolerance.
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const ir::Node& n = m.nodes[i];
    const ir::NodeId id(static_cast<int32_t>(i));
    for (ir::SurfaceId sid : std::set<ir::SurfaceId>(n.contacts.begin(), n.contacts.end())) {
      const ir::Surface& s = m.surfaces[sid.index()];
      if (s.anchor_a == id || s.anchor_b == id) continue;
      const auto d = signed_distance(m, s, n.position);
      if (d && *d - n.radius < -1e-9) report_contact(cx, i, sid.index(), n.radius - *d);
    }
  }
  std::set<std::pair<size_t, size_t>> seen;  // (node, surface): one report for both
  for (const auto& e : m.elements)
    for (const auto& w : e.wraps)
      for (size_t k : {size_t{w.segment}, size_t{w.segment} + 1}) {
        if (k >= e.path.size() || w.surface.index() >= m.surfaces.size()) continue;
        const size_t i = e.path[k].index();
        const ir::Surface& s = m.surfaces[w.surface.index()];
        const ir::NodeId id(static_cast<int32_t>(i));
        if (s.anchor_a == id || s.anchor_b == id) continue;
        const auto d = signed_distance(m, s, m.nodes[i].position);
        if (!d || *d >= -geometry::surface_tolerance(s.radius)) continue;
        if (seen.insert({i, w.surface.index()}).second)
          report_wrap_end(cx, i, w.surface.index(), e.name, -*d);
      }
}

}  // namespace sinew::lint
