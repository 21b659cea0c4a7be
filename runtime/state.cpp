#include "runtime/state.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace sinew::runtime {
namespace {

using Eigen::Index;
using Eigen::Vector3d;

Index col(int32_t i) { return static_cast<Index>(i); }
Index col(size_t i) { return static_cast<Index>(i); }

std::span<const std::array<double, 2>> table_of(const Model& model, const PackedLaw& law) {
  return {model.table_points.data() + law.table_begin, law.table_end - law.table_begin};
}

/// Centre and axis of surface `s` at positions x (anchored surfaces follow their nodes).
void surface_frame(const Model& model, const Eigen::Matrix3Xd& x, size_t s, Vector3d& center,
                   Vector3d& axis) {
  const PackedSurface& surf = model.surfaces[s];
  center = surf.center;
  axis = surf.axis;
  if (surf.anchor_a >= 0) center = x.col(col(surf.anchor_a));
  if (surf.anchor_a >= 0 && surf.anchor_b >= 0) {
    const Vector3d d = x.col(col(surf.anchor_b)) - x.col(col(surf.anchor_a));
    if (d.norm() > 0) axis = d.normalized();
  }
}

/// Outward normal and signed clearance (mm) of point p from surface s, minus `clearance`.
double surface_gap(const Model& model, const Eigen::Matrix3Xd& x, size_t s, const Vector3d& p,
                   double clearance, Vector3d& normal) {
  Vector3d center, axis;
  surface_frame(model, x, s, center, axis);
  Vector3d d = p - center;
  if (model.surfaces[s].kind == ir::SurfaceKind::cylinder) d -= d.dot(axis) * axis;
  const double dist = d.norm();
  normal = dist > 0 ? Vector3d(d / dist) : Vector3d::UnitZ();
  return dist - model.surfaces[s].radius - clearance;
}

/// The push of a strand on surface s (minus the surface's reaction R on it) passed to the
/// surface's anchor nodes, split along a cylinder's axis at the contact's position.
void load_anchors(const Model& model, Workspace& ws, size_t s, const Vector3d& reaction,
                  const Vector3d& where) {
  const PackedSurface& surf = model.surfaces[s];
  if (surf.anchor_a < 0) return;
  double t = 0;
  if (surf.anchor_b >= 0) {
    const Vector3d xa = ws.x.col(col(surf.anchor_a)), xb = ws.x.col(col(surf.anchor_b));
    const double len2 = (xb - xa).squaredNorm();
    if (len2 > 0) t = std::clamp((where - xa).dot(xb - xa) / len2, 0.0, 1.0);
    ws.force.col(col(surf.anchor_b)) -= t * reaction;
  }
  ws.force.col(col(surf.anchor_a)) -= (1 - t) * reaction;
}

/// Each element's tension pulls the ends of its segments (and loads the surfaces it wraps).
void apply_tensions(const Model& model, Workspace& ws) {
  for (size_t e = 0; e < model.elements(); ++e) {
    const uint32_t begin = model.path_begin[e], end = model.path_begin[e + 1];
    const double tension = ws.tension[e];
    for (uint32_t p = begin; p + 1 < end; ++p) {
      const SegmentGeometry& g = ws.seg[p];
      ws.force.col(col(model.path_nodes[p])) += tension * g.dir_a;
      ws.force.col(col(model.path_nodes[p + 1])) += tension * g.dir_b;
      if (model.seg_wrap[p] < 0 || !g.wrapped) continue;
      const size_t first = static_cast<size_t>(model.seg_wrap[p]);
      for (size_t w = first; w < first + model.seg_wraps[p]; ++w) {
        const SegmentGeometry& piece = ws.wrap[w];
        if (!piece.wrapped) continue;
        const size_t s = static_cast<size_t>(model.wraps[w].surface);
        const Vector3d reaction = tension * (piece.dir_a + piece.dir_b);
        ws.surface_force.col(col(s)) += reaction;
        load_anchors(model, ws, s, reaction, 0.5 * (piece.tangent_a + piece.tangent_b));
      }
    }
  }
}

void element_forces(const Model& model, Workspace& ws) {
  for (size_t e = 0; e < model.elements(); ++e) {
    const uint32_t begin = model.path_begin[e], end = model.path_begin[e + 1];
    double l = 0;
    for (uint32_t p = begin; p + 1 < end; ++p) {
      ws.seg[p] = segment_geometry(model, ws.x, p, ws.wrap);
      l += ws.seg[p].length;
    }
    const PackedLaw& law = model.laws[e];
    const LawValue v = law_eval(law, l, table_of(model, law));
    ws.length[e] = l;
    ws.tension[e] = v.tension;
    ws.tangent[e] = v.tangent;
  }
  apply_tensions(model, ws);
}

/// A contact is active while its node sits on the surface and is pushed into it; the surface
/// then cancels the normal push (never pulls).
void contact_forces(const Model& model, Workspace& ws) {
  for (size_t c = 0; c < model.contacts.size(); ++c) {
    const Contact& ct = model.contacts[c];
    const size_t node = static_cast<size_t>(ct.node);
    ws.contact_active[c] = 0;
    ws.contact_force[c] = 0;
    if (!model.is_primary[node] || model.dof_count[node] == 0) continue;  // documented limit
    const size_t s = static_cast<size_t>(ct.surface);
    Vector3d n;
    const double gap = surface_gap(model, ws.x, s, ws.x.col(col(ct.node)),
                                   model.node_radius[static_cast<size_t>(ct.node)], n);
    ws.contact_normal[c] = n;
    const double push = ws.force.col(col(ct.node)).dot(n);
    const bool active = ws.contact_hold.empty() ? gap <= 1e-9 && push < 0 : ws.contact_hold[c] != 0;
    ws.contact_active[c] = active ? 1 : 0;
    const double normal = ws.contact_given.empty() ? -push : ws.contact_given[c];
    ws.contact_force[c] = active ? normal : 0;
    if (!active) continue;
    const Vector3d reaction = normal * n;
    ws.force.col(col(ct.node)) += reaction;
    ws.surface_force.col(col(s)) += reaction;
    load_anchors(model, ws, s, reaction, ws.x.col(col(ct.node)));
  }
}

void gather(const Model& model, Workspace& ws) {
  ws.primary_force.setZero();
  for (size_t i = 0; i < model.nodes(); ++i)
    for (size_t k = 0; k < 2; ++k)
      if (model.weight[i][k] != 0)
        ws.primary_force.col(col(model.source[i][k])) += model.weight[i][k] * ws.force.col(col(i));
  for (size_t i = 0; i < model.nodes(); ++i) {
    const int32_t off = model.dof_offset[i];
    for (uint8_t j = 0; j < model.dof_count[i]; ++j)
      ws.gen_force[off + j] = model.basis[i].col(j).dot(ws.primary_force.col(col(i)));
  }
}

}  // namespace

void init_workspace(const Model& model, Workspace& ws) {
  const Index n = col(model.nodes()), dof = model.dof;
  ws.q = Eigen::VectorXd::Zero(dof);
  ws.q_trial = Eigen::VectorXd::Zero(dof);
  ws.gen_force = Eigen::VectorXd::Zero(dof);
  ws.x = model.start;
  ws.x_trial = model.start;
  ws.force = Eigen::Matrix3Xd::Zero(3, n);
  ws.primary_force = Eigen::Matrix3Xd::Zero(3, n);
  ws.length.assign(model.elements(), 0);
  ws.tension.assign(model.elements(), 0);
  ws.tangent.assign(model.elements(), 0);
  ws.seg.assign(model.path_nodes.size(), SegmentGeometry{});
  ws.wrap.assign(model.wraps.size(), SegmentGeometry{});
  ws.wrap_scratch.assign(model.wraps.size(), SegmentGeometry{});
  ws.surface_force = Eigen::Matrix3Xd::Zero(3, col(model.surfaces.size()));
  ws.contact_normal.assign(model.contacts.size(), Vector3d::UnitZ());
  ws.contact_force.assign(model.contacts.size(), 0);
  ws.contact_active.assign(model.contacts.size(), 0);
}

void swap_states(Workspace& a, Workspace& b) {
  a.q.swap(b.q);
  a.x.swap(b.x);
  a.force.swap(b.force);
  a.primary_force.swap(b.primary_force);
  a.gen_force.swap(b.gen_force);
  a.length.swap(b.length);
  a.tension.swap(b.tension);
  a.tangent.swap(b.tangent);
  a.seg.swap(b.seg);
  a.wrap.swap(b.wrap);
  a.surface_force.swap(b.surface_force);
  a.contact_normal.swap(b.contact_normal);
  a.contact_force.swap(b.contact_force);
  a.contact_active.swap(b.contact_active);
  std::swap(a.energy, b.energy);
}

void compute_positions(const Model& model, const Eigen::VectorXd& q, Eigen::Matrix3Xd& x) {
  for (size_t i = 0; i < model.nodes(); ++i) {
    if (!model.is_primary[i]) continue;
    Vector3d p = model.start.col(col(i));
    const int32_t off = model.dof_offset[i];
    for (uint8_t j = 0; j < model.dof_count[i]; ++j) p += q[off + j] * model.basis[i].col(j);
    x.col(col(i)) = p;
  }
  for (size_t i = 0; i < model.nodes(); ++i)
    if (!model.is_primary[i])
      x.col(col(i)) = model.weight[i][0] * x.col(col(model.source[i][0])) +
                      model.weight[i][1] * x.col(col(model.source[i][1]));
}

namespace {

/// Wrap w's surface where it is at positions x, with the wrap's side.
Obstacle obstacle_of(const Model& model, const Eigen::Matrix3Xd& x, size_t w) {
  const PackedWrap& wrap = model.wraps[w];
  const size_t s = static_cast<size_t>(wrap.surface);
  Obstacle o;
  surface_frame(model, x, s, o.center, o.axis);
  o.cylinder = model.surfaces[s].kind == ir::SurfaceKind::cylinder;
  o.radius = model.surfaces[s].radius;
  o.side = wrap.side;
  return o;
}

/// A segment over wraps first .. first + count - 1 (count >= 2), in order. Up to kInline
/// surfaces on the stack; a longer list allocates (never seen in models).
SegmentGeometry over_sequence(const Model& model, const Eigen::Matrix3Xd& x, const Vector3d& a,
                              const Vector3d& b, size_t first, size_t count,
                              std::span<SegmentGeometry> pieces) {
  constexpr size_t kInline = 8;
  std::array<Obstacle, kInline> inline_obstacles;
  std::array<SegmentGeometry, kInline> inline_pieces;
  std::vector<Obstacle> many_obstacles;
  std::vector<SegmentGeometry> many_pieces;
  std::span<Obstacle> obstacles(inline_obstacles.data(), std::min(count, kInline));
  if (count > kInline) obstacles = many_obstacles = std::vector<Obstacle>(count);
  for (size_t k = 0; k < count; ++k) obstacles[k] = obstacle_of(model, x, first + k);
  std::span<SegmentGeometry> out;
  if (pieces.size() >= first + count)
    out = pieces.subspan(first, count);
  else if (count <= kInline)
    out = std::span<SegmentGeometry>(inline_pieces.data(), count);
  else
    out = many_pieces = std::vector<SegmentGeometry>(count);
  return wrap_sequence(a, b, obstacles, out);
}

}  // namespace

int wrap_ends_inside(const Model& model, const Eigen::Matrix3Xd& x) {
  int inside = 0;
  for (size_t w = 0; w < model.wraps.size(); ++w) {
    const Obstacle o = obstacle_of(model, x, w);
    const size_t p = model.path_begin[static_cast<size_t>(model.wraps[w].element)] +
                     static_cast<size_t>(model.wraps[w].segment);
    for (size_t k : {p, p + 1}) {
      const double d = geometry::surface_distance(x.col(col(model.path_nodes[k])), o.center,
                                                  o.cylinder ? &o.axis : nullptr);
      if (d < o.radius - geometry::surface_tolerance(o.radius)) ++inside;
    }
  }
  return inside;
}

WrapEnd lowest_wrap_end(const Model& model, const Eigen::Matrix3Xd& x, double margin) {
  WrapEnd out;
  for (size_t w = 0; w < model.wraps.size(); ++w) {
    const Obstacle o = obstacle_of(model, x, w);
    const size_t p = model.path_begin[static_cast<size_t>(model.wraps[w].element)] +
                     static_cast<size_t>(model.wraps[w].segment);
    for (size_t k : {p, p + 1}) {
      const int32_t node = model.path_nodes[k];
      const double height =
          geometry::surface_distance(x.col(col(node)), o.center, o.cylinder ? &o.axis : nullptr) -
          o.radius;
      if (height <= margin && (out.wrap < 0 || height < out.height))
        out = {static_cast<int32_t>(w), node, height};
    }
  }
  return out;
}

SegmentGeometry segment_geometry(const Model& model, const Eigen::Matrix3Xd& x, size_t p,
                                 std::span<SegmentGeometry> pieces) {
  const Vector3d a = x.col(col(model.path_nodes[p])), b = x.col(col(model.path_nodes[p + 1]));
  const int32_t w = model.seg_wrap[p];
  if (w < 0) return straight_segment(a, b);
  const size_t first = static_cast<size_t>(w), count = model.seg_wraps[p];
  if (count > 1) return over_sequence(model, x, a, b, first, count, pieces);
  const SegmentGeometry g = obstacle_segment(a, b, obstacle_of(model, x, first));
  if (pieces.size() > first) pieces[first] = g;  // one surface: its piece is the segment
  return g;
}

void evaluate(const Model& model, Workspace& ws, bool with_energy) {
  compute_positions(model, ws.q, ws.x);
  ws.force = model.load;
  ws.surface_force.setZero();
  element_forces(model, ws);
  contact_forces(model, ws);
  gather(model, ws);
  if (!with_energy) return;
  double energy = 0;
  for (size_t e = 0; e < model.elements(); ++e)
    energy += law_energy(model.laws[e], ws.length[e], table_of(model, model.laws[e]));
  energy -= (model.load.cwiseProduct(ws.x - model.start)).sum();
  ws.energy = energy;
}

void forces_from_tensions(const Model& model, Workspace& ws) {
  ws.force = model.load;
  ws.surface_force.setZero();
  apply_tensions(model, ws);
  contact_forces(model, ws);
  gather(model, ws);
}

double energy_at(const Model& model, const Eigen::VectorXd& q, Workspace& ws) {
  compute_positions(model, q, ws.x_trial);
  double energy = -(model.load.cwiseProduct(ws.x_trial - model.start)).sum();
  for (size_t e = 0; e < model.elements(); ++e) {
    double l = 0;
    for (uint32_t p = model.path_begin[e]; p + 1 < model.path_begin[e + 1]; ++p)
      l += segment_geometry(model, ws.x_trial, p, ws.wrap_scratch).length;
    energy += law_energy(model.laws[e], l, table_of(model, model.laws[e]));
  }
  return energy;
}

void project_contacts(const Model& model, Eigen::VectorXd& q, Eigen::Matrix3Xd& x,
                      const std::vector<uint8_t>* hold) {
  compute_positions(model, q, x);
  if (model.contacts.empty()) return;
  for (size_t c = 0; c < model.contacts.size(); ++c) {
    const Contact& ct = model.contacts[c];
    const size_t i = static_cast<size_t>(ct.node);
    if (!model.is_primary[i] || model.dof_count[i] == 0) continue;
    Vector3d n;
    const double gap = surface_gap(model, x, static_cast<size_t>(ct.surface), x.col(col(i)),
                                   model.node_radius[i], n);
    if (gap >= 0 && !(hold && (*hold)[c])) continue;
    // Move out along the normal, as far as the node's kind allows (least squares in its basis).
    const int32_t off = model.dof_offset[i];
    for (uint8_t j = 0; j < model.dof_count[i]; ++j)
      q[off + j] += -gap * model.basis[i].col(j).dot(n);
  }
  compute_positions(model, q, x);
}

Eigen::Matrix3d contact_curvature(const Model& model, const Workspace& ws, size_t c) {
  const Contact& ct = model.contacts[c];
  const size_t s = static_cast<size_t>(ct.surface);
  Vector3d center, axis;
  surface_frame(model, ws.x, s, center, axis);
  Vector3d d = ws.x.col(col(ct.node)) - center;
  Eigen::Matrix3d p = Eigen::Matrix3d::Identity();
  if (model.surfaces[s].kind == ir::SurfaceKind::cylinder) {
    d -= d.dot(axis) * axis;
    p -= axis * axis.transpose();
  }
  const double dist = d.norm();
  if (dist <= 0) return Eigen::Matrix3d::Zero();
  const Vector3d n = d / dist;
  return (p - n * n.transpose()) / dist;
}

double contact_gap(const Model& model, const Workspace& ws, size_t c) {
  const Contact& ct = model.contacts[c];
  Vector3d n;
  return surface_gap(model, ws.x, static_cast<size_t>(ct.surface), ws.x.col(col(ct.node)),
                     model.node_radius[static_cast<size_t>(ct.node)], n);
}

int32_t collapsed_segment(const Model& model, const Workspace& ws, double min_tension) {
  for (size_t e = 0; e < model.elements(); ++e) {
    if (!(std::abs(ws.tension[e]) > min_tension)) continue;
    for (uint32_t p = model.path_begin[e]; p + 1 < model.path_begin[e + 1]; ++p)
      if (!ws.seg[p].wrapped && ws.seg[p].length == 0) return static_cast<int32_t>(p);
  }
  return -1;
}

Residual max_residual(const Model& model, const Workspace& ws) {
  Residual r;
  for (size_t i = 0; i < model.nodes(); ++i) {
    const int32_t off = model.dof_offset[i];
    if (off < 0) continue;
    const double v = ws.gen_force.segment(off, model.dof_count[i]).norm();
    if (!(v <= r.value)) {  // also catches NaN, which must win
      r.value = v;
      r.node = static_cast<int32_t>(i);
    }
  }
  return r;
}

}  // namespace sinew::runtime
