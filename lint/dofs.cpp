#include "lint/dofs.hpp"

#include <cmath>
#include <optional>

#include "lint/vec3.hpp"
#include "lint/wrap_tangents.hpp"

namespace sinew::lint {
namespace {

using ir::Vec3;

using vec::cross;
using vec::scale;
using vec::sub;
using vec::unit;
double dot3(const Vec3& a, const Vec3& b) { return vec::dot(a, b); }
Vec3 add3(const Vec3& a, const Vec3& b) { return vec::add(a, b); }

// Orthonormalises 3-vectors, dropping any that are (nearly) in the span of earlier ones.
std::vector<Vec3> orthonormal(const std::vector<Vec3>& vs) {
  std::vector<Vector> basis;
  std::vector<Vector> in;
  for (const Vec3& v : vs) in.push_back({v[0], v[1], v[2]});
  extend_basis(basis, in, 1e-9);
  std::vector<Vec3> out;
  for (const auto& b : basis) out.push_back({b[0], b[1], b[2]});
  return out;
}

// Unit normal of the plane holding every node, if there is one.
std::optional<Vec3> common_plane(const ir::Model& m) {
  if (m.nodes.size() < 3) return std::nullopt;
  const Vec3& p0 = m.nodes[0].position;
  std::optional<Vec3> normal;
  double scale = 1e-300;
  for (const auto& n : m.nodes) scale = std::max(scale, distance(n.position, p0));
  for (size_t i = 1; i < m.nodes.size() && !normal; ++i)
    for (size_t j = i + 1; j < m.nodes.size() && !normal; ++j) {
      Vec3 c = cross(sub(m.nodes[i].position, p0), sub(m.nodes[j].position, p0));
      if (std::sqrt(dot3(c, c)) > 1e-6 * scale * scale) normal = unit(c);
      if (j > i + 64) break;  // enough tries for a non-degenerate triple
    }
  if (!normal) return std::nullopt;
  for (const auto& n : m.nodes)
    if (std::abs(dot3(sub(n.position, p0), *normal)) > 1e-9 * scale) return std::nullopt;
  return normal;
}

// Directions from the node to the other end of each segment that meets it.
std::vector<Vec3> link_directions(const Context& cx, size_t i) {
  const ir::Model& m = cx.model();
  std::vector<Vec3> out;
  for (ir::ElementId e : cx.elements_at(ir::NodeId(static_cast<int32_t>(i)))) {
    const auto& path = m.element(e).path;
    for (size_t k = 0; k < path.size(); ++k) {
      if (path[k].index() != i) continue;
      for (size_t nb : {k - 1, k + 1})
        if (nb < path.size())
          if (auto u = unit(sub(m.node(path[nb]).position, m.nodes[i].position))) out.push_back(*u);
    }
  }
  return out;
}

std::vector<Vec3> own_directions(const Context& cx, size_t i) {
  const ir::Node& n = cx.model().nodes[i];
  std::vector<Vec3> free = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  if (cx.held(ir::NodeId(static_cast<int32_t>(i))) || n.kind == ir::NodeKind::insertion) return {};
  auto axis = unit(n.axis);
  auto links = link_directions(cx, i);
  if (n.kind == ir::NodeKind::slider) {
    if (!axis && !links.empty()) axis = links[0];
    return axis ? std::vector<Vec3>{*axis} : free;
  }
  if (n.kind == ir::NodeKind::hinge) {
    for (size_t a = 0; !axis && a < links.size(); ++a)
      for (size_t b = a + 1; !axis && b < links.size(); ++b) axis = unit(cross(links[a], links[b]));
    if (!axis) return free;
    std::vector<Vec3> dirs = orthonormal({*axis, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
    return {dirs[1], dirs[2]};
  }
  return free;
}

// The first-order change of segment j's length as its end nodes move: unit(x_a - t_a) . da +
// unit(x_b - t_b) . db, with t_a, t_b the points the path runs to from each end: the other node
// for a straight segment, the tangent points of a wrap. A wrap over an anchored surface also
// changes as the anchors move (by translation only, to first order; a cylinder's share split
// at the tangent points' midpoint, as the runtime passes the wrap's reaction).
template <class Add>
void add_segment_row(const ir::Model& m, const ir::Element& el, size_t j, Add&& add) {
  size_t ia = el.path[j].index(), ib = el.path[j + 1].index();
  const Vec3 &a = m.nodes[ia].position, &b = m.nodes[ib].position;
  const ir::Surface* surface = nullptr;
  std::optional<WrapTangents> t;
  for (const ir::Wrap& w : el.wraps)
    if (w.segment == j && w.surface.index() < m.surfaces.size()) {
      surface = &m.surfaces[w.surface.index()];
      t = wrap_tangents(m, *surface, w.side, a, b);
      break;
    }
  auto ua = unit(sub(a, t ? t->at_a : b)), ub = unit(sub(b, t ? t->at_b : a));
  if (ua) add(ia, *ua, 1.0);
  if (ub) add(ib, *ub, 1.0);
  if (!t || !surface->anchor_a || !ua || !ub) return;
  Vec3 moved = scale(add3(*ua, *ub), -1);  // d(length)/d(surface translation)
  double share_b = 0;
  if (surface->kind == ir::SurfaceKind::cylinder && surface->anchor_b) {
    Vec3 pa = m.node(*surface->anchor_a).position,
         axis = sub(m.node(*surface->anchor_b).position, pa);
    double len2 = dot3(axis, axis);
    Vec3 mid = scale(add3(t->at_a, t->at_b), 0.5);
    share_b = len2 > 0 ? dot3(sub(mid, pa), axis) / len2 : 0;
  }
  add(surface->anchor_a->index(), moved, 1 - share_b);
  if (share_b != 0) add(surface->anchor_b->index(), moved, share_b);
}

// A contact holds its node along the surface's outward normal n (to first order the lint
// assumes the node presses on it, as a node listed with `contact=` is meant to): the gap changes
// by n . (motion of the node) - n . (motion of the surface), an anchored surface moving with its
// anchor nodes (a cylinder's axis point nearest the node split between them, as the runtime
// passes contact reactions). Calls add(node, g, weight) for each term; a node on the centre
// or axis has no normal and gives nothing.
template <class Add>
void add_contact_row(const ir::Model& m, size_t i, const ir::Surface& s, Add&& add) {
  const Vec3& x = m.nodes[i].position;
  Vec3 c = s.anchor_a ? m.node(*s.anchor_a).position : s.center;
  Vec3 axis = s.axis;
  if (s.anchor_a && s.anchor_b) axis = sub(m.node(*s.anchor_b).position, c);
  Vec3 d = sub(x, c);
  double along = 0;  // cylinder: the nearest axis point's parameter along anchor_a -> anchor_b
  if (s.kind == ir::SurfaceKind::cylinder) {
    double len2 = dot3(axis, axis);
    if (len2 <= 0) return;
    along = dot3(d, axis) / len2;
    for (size_t k = 0; k < 3; ++k) d[k] -= along * axis[k];
  }
  auto n = unit(d);
  if (!n) return;
  add(i, *n, 1.0);
  if (!s.anchor_a) return;
  bool split = s.kind == ir::SurfaceKind::cylinder && s.anchor_b;
  add(s.anchor_a->index(), *n, split ? -(1 - along) : -1.0);
  if (split) add(s.anchor_b->index(), *n, -along);
}

}  // namespace

Dofs build_dofs(const Context& cx) {
  const ir::Model& m = cx.model();
  Dofs d;
  auto plane = common_plane(m);
  d.planar = plane.has_value();
  d.basis.resize(m.nodes.size());
  d.first_col.resize(m.nodes.size());
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    std::vector<Vec3> dirs = own_directions(cx, i);
    if (plane) {  // keep only in-plane motion: out of plane, only tension holds a planar net
      for (Vec3& v : dirs)
        v = sub(v, {dot3(v, *plane) * (*plane)[0], dot3(v, *plane) * (*plane)[1],
                    dot3(v, *plane) * (*plane)[2]});
      dirs = orthonormal(dirs);
    }
    d.basis[i] = dirs;
    d.first_col[i] = d.cols;
    d.cols += dirs.size();
  }
  // Adds `weight * g . (motion of node i)` to `row`, following insertions to their bone.
  auto add = [&](auto&& self, std::map<size_t, double>& row, size_t i, const Vec3& g, double weight,
                 int depth) -> void {
    const ir::Node& n = m.nodes[i];
    if (n.kind == ir::NodeKind::insertion && n.bone && n.bone->index() < m.elements.size() &&
        depth < 8) {
      const auto& bone = m.element(*n.bone).path;
      if (bone.size() < 2) return;
      self(self, row, bone.front().index(), g, weight * (1 - n.t), depth + 1);
      self(self, row, bone.back().index(), g, weight * n.t, depth + 1);
      return;
    }
    for (size_t k = 0; k < d.basis[i].size(); ++k)
      row[d.first_col[i] + k] += weight * dot3(g, d.basis[i][k]);
  };
  // Keeps a row without its (near) zero entries, unless nothing is left, tagged with `what`.
  auto keep = [&d](std::map<size_t, double> row, size_t what) {
    for (auto it = row.begin(); it != row.end();)
      it = std::abs(it->second) < 1e-12 ? row.erase(it) : std::next(it);
    if (row.empty()) return;
    d.rows.push_back(std::move(row));
    d.row_element.push_back(what);
  };
  for (size_t e = 0; e < m.elements.size(); ++e) {
    const ir::Element& el = m.elements[e];
    if (el.law.kind == ir::LawKind::force_source) continue;
    std::map<size_t, double> row;
    for (size_t j = 0; j + 1 < el.path.size(); ++j)
      add_segment_row(m, el, j,
                      [&](size_t node, const Vec3& g, double w) { add(add, row, node, g, w, 0); });
    keep(std::move(row), e);
  }
  for (size_t i = 0; i < m.nodes.size(); ++i)
    for (ir::SurfaceId s : m.nodes[i].contacts) {
      if (s.index() >= m.surfaces.size()) continue;
      std::map<size_t, double> row;
      add_contact_row(m, i, m.surfaces[s.index()],
                      [&](size_t node, const Vec3& g, double w) { add(add, row, node, g, w, 0); });
      keep(std::move(row), kContactRow);
    }
  return d;
}

}  // namespace sinew::lint
