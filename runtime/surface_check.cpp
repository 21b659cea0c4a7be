#include "runtime/surface_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace sinew::runtime {
namespace {

using Eigen::Vector3d;

Eigen::Index col(int32_t i) { return static_cast<Eigen::Index>(i); }

struct Placed {
  Vector3d center, axis;  ///< mm, unit (axis only for cylinders)
  bool cylinder = false;
  double radius = 0;  ///< mm
  /// mm: a cylinder between two anchors (a bone's) is checked only along the bone, from
  /// `center` (anchor a) to this far along the axis; infinite (fixed cylinders) otherwise.
  double extent = std::numeric_limits<double>::infinity();
};

/// Surface s where it is at positions x (anchored surfaces follow their nodes, as in state.cpp).
Placed place(const Model& model, const Eigen::Matrix3Xd& x, size_t s) {
  const PackedSurface& surf = model.surfaces[s];
  Placed p{surf.center, surf.axis, surf.kind == ir::SurfaceKind::cylinder, surf.radius};
  if (surf.anchor_a >= 0) p.center = x.col(col(surf.anchor_a));
  if (surf.anchor_a >= 0 && surf.anchor_b >= 0) {
    const Vector3d d = x.col(col(surf.anchor_b)) - x.col(col(surf.anchor_a));
    if (d.norm() > 0) p.axis = d.normalized();
    if (p.cylinder) p.extent = d.norm();
  }
  return p;
}

/// Distance (mm) of point q from the sphere's centre or the cylinder's axis.
double distance(const Placed& s, const Vector3d& q) {
  return geometry::surface_distance(q, s.center, s.cylinder ? &s.axis : nullptr);
}

/// Least distance (mm) of the straight part p -> q from the centre or the axis: the closest
/// point of a segment to a point, or (cylinder) to a line, in the plane normal to the axis.
double distance(const Placed& s, const Vector3d& p_in, const Vector3d& q_in) {
  Vector3d p = p_in, q = q_in;
  if (s.cylinder && std::isfinite(s.extent)) {  // clip to 0 <= h <= extent along the axis
    const double hp = (p - s.center).dot(s.axis), hq = (q - s.center).dot(s.axis);
    double t0 = 0, t1 = 1;
    if (hp == hq) {
      if (hp < 0 || hp > s.extent) return std::numeric_limits<double>::infinity();
    } else {
      t0 = std::clamp(-hp / (hq - hp), 0.0, 1.0);
      t1 = std::clamp((s.extent - hp) / (hq - hp), 0.0, 1.0);
      if (t0 > t1) std::swap(t0, t1);
      if (t1 <= t0) return std::numeric_limits<double>::infinity();
    }
    p = p_in + t0 * (q_in - p_in);
    q = p_in + t1 * (q_in - p_in);
  }
  Vector3d a = p - s.center, d = q - p;
  if (s.cylinder) {
    a -= a.dot(s.axis) * s.axis;
    d -= d.dot(s.axis) * s.axis;
  }
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp(-a.dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + t * d).norm();
}

bool is_strand(const ir::Model& m, size_t e) { return m.elements[e].kind != ir::ElementKind::bone; }

/// The points of segment p's path where straight parts meet: a, each touched piece's tangent
/// points in order, b.
void corners(const Model& model, const Workspace& ws, size_t p, std::vector<Vector3d>& pts) {
  pts.assign(1, ws.x.col(col(model.path_nodes[p])));
  if (model.seg_wrap[p] >= 0 && ws.seg[p].wrapped) {
    const size_t first = static_cast<size_t>(model.seg_wrap[p]);
    for (size_t w = first; w < first + model.seg_wraps[p]; ++w)
      if (ws.wrap[w].wrapped) {
        pts.push_back(ws.wrap[w].tangent_a);
        pts.push_back(ws.wrap[w].tangent_b);
      }
  }
  pts.push_back(ws.x.col(col(model.path_nodes[p + 1])));
}

enum class Listed { no, touched, untouched };

/// Whether segment p wraps surface s, and if so whether its path touches it.
Listed wraps_surface(const Model& model, const Workspace& ws, size_t p, size_t s) {
  if (model.seg_wrap[p] < 0) return Listed::no;
  Listed out = Listed::no;
  const size_t first = static_cast<size_t>(model.seg_wrap[p]);
  for (size_t w = first; w < first + model.seg_wraps[p]; ++w) {
    if (static_cast<size_t>(model.wraps[w].surface) != s) continue;
    if (ws.wrap[w].wrapped) return Listed::touched;
    out = Listed::untouched;
  }
  return out;
}

/// True when an end of segment p is inside surface s (S7010's case, reported there).
bool end_inside(const Model& model, const Workspace& ws, size_t p, const Placed& s) {
  for (size_t k : {p, p + 1})
    if (s.radius - distance(s, ws.x.col(col(model.path_nodes[k]))) > surface_tolerance(s.radius))
      return true;
  return false;
}

void ends_inside(const Model& model, const Workspace& ws, std::vector<SurfaceFinding>& out) {
  for (const PackedWrap& w : model.wraps) {
    const size_t p =
        model.path_begin[static_cast<size_t>(w.element)] + static_cast<size_t>(w.segment);
    const Placed s = place(model, ws.x, static_cast<size_t>(w.surface));
    for (size_t k : {p, p + 1}) {
      const int32_t node = model.path_nodes[k];
      const double depth = s.radius - distance(s, ws.x.col(col(node)));
      if (depth <= surface_tolerance(s.radius)) continue;
      out.push_back({SurfaceFinding::Kind::end_inside, ir::ElementId(w.element),
                     static_cast<uint32_t>(w.segment), ir::SurfaceId(w.surface), ir::NodeId(node),
                     depth, s.radius});
    }
  }
}

void passes_through(const ir::Model& ir_model, const Model& model, const Workspace& ws,
                    std::vector<SurfaceFinding>& out) {
  std::vector<Placed> placed;
  if (model.surfaces.empty()) return;
  for (size_t s = 0; s < model.surfaces.size(); ++s) placed.push_back(place(model, ws.x, s));
  std::vector<Vector3d> pts;  // one buffer for every segment's corners
  for (size_t e = 0; e < model.elements(); ++e) {
    if (!is_strand(ir_model, e)) continue;
    for (uint32_t p = model.path_begin[e]; p + 1 < model.path_begin[e + 1]; ++p) {
      corners(model, ws, p, pts);
      for (size_t s = 0; s < placed.size(); ++s) {
        // A surface the segment wraps is checked only where the path missed it: touched, its
        // straight parts are tangent to it; with an end inside, S7010 says so.
        const Listed listed = wraps_surface(model, ws, p, s);
        if (listed == Listed::touched) continue;
        if (listed == Listed::untouched && end_inside(model, ws, p, placed[s])) continue;
        double nearest = placed[s].radius;
        for (size_t k = 0; k + 1 < pts.size(); k += 2)  // straight parts: a-t1, t2-t3, ..., -b
          nearest = std::min(nearest, distance(placed[s], pts[k], pts[k + 1]));
        const double depth = placed[s].radius - nearest;
        if (depth <= surface_tolerance(placed[s].radius)) continue;
        out.push_back({SurfaceFinding::Kind::pass_through, ir::ElementId(static_cast<int32_t>(e)),
                       p - model.path_begin[e], ir::SurfaceId(static_cast<int32_t>(s)),
                       ir::NodeId(), depth, placed[s].radius, listed == Listed::untouched});
      }
    }
  }
}

/// Unit direction from the surface's centre (a cylinder: its axis, across it) to the middle of
/// wrap piece g, or zero when the piece is near a half turn (its middle is ill-defined).
Vector3d arc_side(const Placed& s, const SegmentGeometry& g) {
  Vector3d v = (g.tangent_a - s.center) + (g.tangent_b - s.center);
  if (s.cylinder) v -= v.dot(s.axis) * s.axis;
  if (v.norm() < 0.1 * s.radius) return Vector3d::Zero();
  return (g.angle > M_PI ? -v : v).normalized();
}

/// Unit direction from the centre (axis) to the nearest point of the straight line a -> b.
Vector3d line_side(const Placed& s, const Vector3d& a, const Vector3d& b) {
  Vector3d p = a - s.center, d = b - a;
  if (s.cylinder) {
    p -= p.dot(s.axis) * s.axis;
    d -= d.dot(s.axis) * s.axis;
  }
  const double dd = d.squaredNorm();
  const Vector3d near = p + (dd > 0 ? std::clamp(-p.dot(d) / dd, 0.0, 1.0) : 0.0) * d;
  return near.norm() < 0.1 * s.radius ? Vector3d::Zero() : Vector3d(near.normalized());
}

/// A shortest-way wrap (side 0) follows its ends: when a solve carries the ends so far that
/// the strand ends up on the other side of the centre from where it wrapped at the start, the
/// path went through the surface on the way (a real strand cannot), and the equilibrium found
/// is not the one the draped strand reaches (S7013).
void changed_sides(const Model& model, const Workspace& ws, std::vector<SurfaceFinding>& out) {
  if (model.wraps.empty()) return;
  std::vector<SegmentGeometry> start(model.wraps.size());
  std::vector<uint8_t> start_wrapped(model.wraps.size(), 0);
  for (size_t p = 0; p < model.seg_wrap.size(); ++p) {
    if (model.seg_wrap[p] < 0) continue;
    const bool wrapped = segment_geometry(model, model.start, p, start).wrapped;
    for (size_t k = 0; k < model.seg_wraps[p]; ++k)
      start_wrapped[static_cast<size_t>(model.seg_wrap[p]) + k] = wrapped;
  }
  for (size_t w = 0; w < model.wraps.size(); ++w) {
    const PackedWrap& pw = model.wraps[w];
    if (pw.side != 0 || !start_wrapped[w] || !start[w].wrapped) continue;
    const size_t p =
        model.path_begin[static_cast<size_t>(pw.element)] + static_cast<size_t>(pw.segment);
    const Placed s0 = place(model, model.start, static_cast<size_t>(pw.surface));
    const Placed s1 = place(model, ws.x, static_cast<size_t>(pw.surface));
    const Vector3d before = arc_side(s0, start[w]);
    const Vector3d after = ws.seg[p].wrapped && ws.wrap[w].wrapped
                               ? arc_side(s1, ws.wrap[w])
                               : line_side(s1, ws.x.col(col(model.path_nodes[p])),
                                           ws.x.col(col(model.path_nodes[p + 1])));
    const double turn = before.dot(after);
    if (before.isZero() || after.isZero() || turn >= 0) continue;
    SurfaceFinding f{SurfaceFinding::Kind::changed_side,
                     ir::ElementId(pw.element),
                     static_cast<uint32_t>(pw.segment),
                     ir::SurfaceId(pw.surface),
                     ir::NodeId(),
                     0.0,
                     s1.radius};
    f.turn_deg = std::acos(std::clamp(turn, -1.0, 1.0)) * 180 / M_PI;
    f.still_wrapped = ws.seg[p].wrapped && ws.wrap[w].wrapped;
    out.push_back(f);
  }
}

}  // namespace

std::vector<SurfaceFinding> check_surfaces(const ir::Model& ir_model, const Model& model,
                                           const Workspace& ws) {
  std::vector<SurfaceFinding> out;
  ends_inside(model, ws, out);
  passes_through(ir_model, model, ws, out);
  changed_sides(model, ws, out);
  return out;
}

}  // namespace sinew::runtime
