// Moment arms, joint torques and the torque check (runtime/arms.hpp).
// The rate of a wrapped length under a rigid turn of some of its points: the path is the
// shortest one over its surfaces, so (envelope theorem) its first-order change is the same as
// when each tangent point rides rigidly on its own surface, which leaves every arc's length
// unchanged; only the straight parts change, each by  u . (v(end) - v(start)),  u its unit
// direction and v(p) = omega x (p - c) for a point that turns (0 for one that stays).
#include "runtime/arms.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

#include "runtime/wrap.hpp"

namespace sinew::runtime {
namespace {

using Eigen::Vector3d;

Vector3d vec(const ir::Vec3& v) { return {v[0], v[1], v[2]}; }

/// Surface s where it is at positions x (as state.cpp: anchored surfaces follow their nodes).
Obstacle place(const ir::Model& m, std::span<const ir::Vec3> x, const ir::Wrap& w) {
  const ir::Surface& s = m.surface(w.surface);
  Obstacle o;
  o.cylinder = s.kind == ir::SurfaceKind::cylinder;
  o.center = vec(s.center);
  o.axis = vec(s.axis);
  o.radius = s.radius;
  o.side = w.side;
  if (s.anchor_a) o.center = vec(x[s.anchor_a->index()]);
  if (s.anchor_a && s.anchor_b) {
    const Vector3d d = vec(x[s.anchor_b->index()]) - vec(x[s.anchor_a->index()]);
    if (d.norm() > 0) o.axis = d.normalized();
  }
  return o;
}

/// One point of a segment's path and whether it turns.
struct PathPoint {
  Vector3d p;
  bool turns = false;
  int32_t surface = -1;  ///< a tangent point: its surface
};

/// The corner points of segments of elements, flattened into one buffer that is reused from
/// element to element and joint to joint (a kept solve's Result allocates O(1) times here).
/// Segment s holds points [segment_start[s], segment_start[s + 1]); each holds a, then each
/// touched surface's entry and exit, then b.
struct Corners {
  std::vector<PathPoint> points;
  std::vector<uint32_t> segment_start{0};
  std::vector<const ir::Wrap*> wraps;   // scratch: one segment's wraps
  std::vector<Obstacle> obstacles;      // scratch: those surfaces, placed
  std::vector<SegmentGeometry> pieces;  // scratch: the wrap solution

  void clear() {
    points.clear();
    segment_start.assign(1, 0);
  }
  size_t segments() const { return segment_start.size() - 1; }
  std::span<const PathPoint> segment(size_t s) const {
    return {points.data() + segment_start[s], points.data() + segment_start[s + 1]};
  }
};

/// Segments [first, last) of a Corners buffer: one element's path.
struct ElementPoints {
  const Corners* corners = nullptr;
  size_t first = 0, last = 0;
  template <class F>
  void for_each_segment(F&& f) const {
    for (size_t s = first; s < last; ++s) f(corners->segment(s));
  }
};

/// Places the wraps of segment k of element e (in the order written, as packed.cpp keeps
/// them) into `c`'s scratch; returns the wrap solution's length or the straight distance.
double solve_segment(const ir::Model& m, std::span<const ir::Vec3> x, const ir::Element& e,
                     size_t k, Corners& c) {
  const Vector3d a = vec(x[e.path[k].index()]), b = vec(x[e.path[k + 1].index()]);
  c.wraps.clear();
  for (const ir::Wrap& w : e.wraps)
    if (w.segment == k && w.surface.valid()) c.wraps.push_back(&w);
  if (c.wraps.empty()) return (b - a).norm();
  c.obstacles.clear();
  for (const ir::Wrap* w : c.wraps) c.obstacles.push_back(place(m, x, *w));
  c.pieces.assign(c.obstacles.size(), SegmentGeometry{});
  return wrap_sequence(a, b, c.obstacles, c.pieces).length;
}

/// Appends the corner points of segment k of element e to `c` as one more segment.
void append_segment(const ir::Model& m, std::span<const ir::Vec3> x, const ir::Element& e, size_t k,
                    const Joint& j, Corners& c) {
  const auto turns_node = [&](ir::NodeId n) { return j.node_moves[n.index()]; };
  c.points.push_back({vec(x[e.path[k].index()]), turns_node(e.path[k])});
  solve_segment(m, x, e, k, c);
  for (size_t i = 0; i < c.wraps.size(); ++i) {
    const SegmentGeometry& piece = c.pieces[i];
    if (!piece.wrapped) continue;
    const bool turns = j.surface_moves[c.wraps[i]->surface.index()];
    c.points.push_back({piece.tangent_a, turns, c.wraps[i]->surface.value});
    c.points.push_back({piece.tangent_b, turns, c.wraps[i]->surface.value});
  }
  c.points.push_back({vec(x[e.path[k + 1].index()]), turns_node(e.path[k + 1])});
  c.segment_start.push_back(static_cast<uint32_t>(c.points.size()));
}

/// Appends every segment of element `id` to `c`; returns them.
ElementPoints append_element(const ir::Model& m, std::span<const ir::Vec3> x, ir::ElementId id,
                             const Joint& j, Corners& c) {
  const ir::Element& e = m.element(id);
  ElementPoints out{&c, c.segments(), c.segments()};
  for (size_t k = 0; k + 1 < e.path.size(); ++k) append_segment(m, x, e, k, j, c);
  out.last = c.segments();
  return out;
}

}  // namespace

double path_length(const ir::Model& m, std::span<const ir::Vec3> x, ir::ElementId id) {
  const ir::Element& e = m.element(id);
  Corners scratch;
  double l = 0;
  for (size_t k = 0; k + 1 < e.path.size(); ++k) l += solve_segment(m, x, e, k, scratch);
  return l;
}

namespace {

/// dL/dtheta from the corner points: each straight part's direction dotted with the change of
/// its ends' rigid-turn velocities about unit axis w through c.
double rate_of(const ElementPoints& segments, const Vector3d& c, const Vector3d& w) {
  const auto velocity = [&](const PathPoint& q) {
    return q.turns ? Vector3d(w.cross(q.p - c)) : Vector3d::Zero();
  };
  double rate = 0;
  segments.for_each_segment([&](std::span<const PathPoint> pts) {
    for (size_t i = 0; i + 1 < pts.size(); i += 2) {  // straight parts: (0,1), (2,3), ...
      const Vector3d d = pts[i + 1].p - pts[i].p;
      if (d.norm() == 0) continue;  // an end on its surface: no straight part
      rate += d.normalized().dot(velocity(pts[i + 1]) - velocity(pts[i]));
    }
  });
  return rate;
}

bool crosses_at(const ElementPoints& segments) {
  bool turns = false, stays = false;
  segments.for_each_segment([&](std::span<const PathPoint> pts) {
    for (const PathPoint& q : pts) (q.turns ? turns : stays) = true;
  });
  return turns && stays;
}

}  // namespace

double length_rate(const ir::Model& m, std::span<const ir::Vec3> x, ir::ElementId id,
                   const Joint& j, const ir::Vec3& axis) {
  Corners c;
  return rate_of(append_element(m, x, id, j, c), vec(x[j.node.index()]), vec(axis));
}

bool crosses(const ir::Model& m, std::span<const ir::Vec3> x, ir::ElementId id, const Joint& j) {
  Corners c;
  return crosses_at(append_element(m, x, id, j, c));
}

namespace {

/// Per unit tension, the moment about `axis` through the joint of the support the ground
/// gives the fixed surfaces that turn with the joint, through element e's wraps over them:
/// the surface's force on each arc balances the pulls of the straight parts at its tangent
/// points, so its moment is minus theirs (exact for spheres and cylinders).
double fixed_surface_moment(const ir::Model& m, const ElementPoints& segments, const Vector3d& c,
                            const Vector3d& axis) {
  const auto pull = [](const Vector3d& from, const Vector3d& to) {
    const Vector3d d = to - from;
    return d.norm() > 0 ? Vector3d(d.normalized()) : Vector3d::Zero();
  };
  double moment = 0;
  segments.for_each_segment([&](std::span<const PathPoint> pts) {
    for (size_t i = 1; i + 2 < pts.size(); i += 2) {  // arcs: (1,2), (3,4), ...
      const ir::Surface& s = m.surface(ir::SurfaceId(pts[i].surface));
      if (s.anchor_a || s.anchor_b || !pts[i].turns) continue;
      const Vector3d arm = (pts[i].p - c).cross(pull(pts[i].p, pts[i - 1].p)) +
                           (pts[i + 1].p - c).cross(pull(pts[i + 1].p, pts[i + 2].p));
      moment -= arm.dot(axis);
    }
  });
  return moment;
}

/// Node k's contacts are all with surfaces that turn: the contact is internal to the side that
/// turns (its push on the surface reaches that surface's anchors).
bool on_turning_surface(const ir::Model& m, const Joint& j, size_t k) {
  const auto& contacts = m.nodes[k].contacts;
  return !contacts.empty() && std::all_of(contacts.begin(), contacts.end(), [&](ir::SurfaceId s) {
    return j.surface_moves[s.index()];
  });
}

/// The moment about `axis` through the joint of the loads, support reactions and contact
/// forces at the nodes that turn (an insertion's reaction is left out: its bone's end
/// nodes' reactions already hold it; so is a contact with a surface that turns too).
double node_moment(const ir::Model& m, const CaseResult& c, std::span<const Vector3d> force,
                   const Joint& j, const Vector3d& axis) {
  const Vector3d centre = vec(c.nodes[j.node.index()].position);
  double moment = 0;
  for (size_t k = 0; k < m.nodes.size(); ++k) {
    if (!j.node_moves[k]) continue;
    const NodeResult& n = c.nodes[k];
    Vector3d f = force[k];
    if (n.reaction && m.nodes[k].kind != ir::NodeKind::insertion) f += vec(*n.reaction);
    if (n.contact && !on_turning_surface(m, j, k)) f += vec(*n.contact);
    moment += (vec(n.position) - centre).cross(f).dot(axis);
  }
  return moment;
}

}  // namespace

JointMechanics joint_mechanics(const ir::Model& m, const CaseResult& c_result,
                               std::optional<ir::CaseId> which) {
  JointMechanics out;
  if (!c_result.report.converged() || c_result.nodes.size() != m.nodes.size() ||
      c_result.elements.size() != m.elements.size())
    return out;
  std::vector<ir::Vec3> x(m.nodes.size());
  for (size_t k = 0; k < x.size(); ++k) x[k] = c_result.nodes[k].position;
  out.joints = find_joints(m, x);
  const ir::LoadCase* lc =
      which && which->index() < m.cases.size() ? &m.cases[which->index()] : nullptr;
  size_t axes = 0;
  for (const Joint& j : out.joints) axes += j.axes.size();
  out.torques.reserve(axes);
  Corners corners;  // reused by every joint
  corners.points.reserve(4 * m.elements.size());
  std::vector<ElementPoints> points(m.elements.size());
  std::vector<ir::ElementId> crossing;
  std::vector<Vector3d> loads(m.nodes.size(), Vector3d::Zero());
  if (lc)
    for (const ir::PointLoad& l : lc->loads) loads[l.node.index()] += vec(l.force);
  for (size_t ji = 0; ji < out.joints.size(); ++ji) {
    const Joint& j = out.joints[ji];
    const Vector3d c = vec(x[j.node.index()]);
    // Each element's wrapped path is placed once per joint and serves every axis.
    corners.clear();
    crossing.clear();
    for (size_t i = 0; i < m.elements.size(); ++i) {
      const ir::ElementId id(static_cast<int32_t>(i));
      points[i] = append_element(m, x, id, j, corners);
      if (crosses_at(points[i])) crossing.push_back(id);
    }
    for (size_t ai = 0; ai < j.axes.size(); ++ai) {
      const Vector3d axis = vec(j.axes[ai].axis);
      JointTorque t{ji, ai, 0, node_moment(m, c_result, loads, j, axis)};
      for (size_t i = 0; i < m.elements.size(); ++i)
        if (!m.elements[i].wraps.empty())
          t.other += c_result.elements[i].tension * fixed_surface_moment(m, points[i], c, axis);
      for (ir::ElementId id : crossing) {
        const double r = -rate_of(points[id.index()], c, axis);
        const double moment = c_result.elements[id.index()].tension * r;
        if (m.element(id).kind == ir::ElementKind::bone) {
          t.other += moment;
          continue;
        }
        out.moment_arms.push_back({id, ji, ai, r});
        t.torque += moment;
      }
      out.torques.push_back(t);
    }
  }
  return out;
}

}  // namespace sinew::runtime
