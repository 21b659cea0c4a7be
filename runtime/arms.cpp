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

/// The wraps of segment k of element e, in the order written (as packed.cpp keeps them).
std::vector<const ir::Wrap*> wraps_of(const ir::Element& e, size_t k) {
  std::vector<const ir::Wrap*> out;
  for (const ir::Wrap& w : e.wraps)
    if (w.segment == k && w.surface.valid()) out.push_back(&w);
  return out;
}

/// One point of a segment's path and whether it turns.
struct PathPoint {
  Vector3d p;
  bool turns = false;
  int32_t surface = -1;  ///< a tangent point: its surface
};

/// The corner points of segment k: a, then each touched surface's entry and exit, then b.
std::vector<PathPoint> segment_points(const ir::Model& m, std::span<const ir::Vec3> x,
                                      const ir::Element& e, size_t k, const Joint* j) {
  const auto turns_node = [&](ir::NodeId n) { return j && j->node_moves[n.index()]; };
  const Vector3d a = vec(x[e.path[k].index()]), b = vec(x[e.path[k + 1].index()]);
  std::vector<PathPoint> out{{a, turns_node(e.path[k])}};
  const auto wraps = wraps_of(e, k);
  if (!wraps.empty()) {
    std::vector<Obstacle> obstacles;
    for (const ir::Wrap* w : wraps) obstacles.push_back(place(m, x, *w));
    std::vector<SegmentGeometry> pieces(obstacles.size());
    wrap_sequence(a, b, obstacles, pieces);
    for (size_t i = 0; i < pieces.size(); ++i) {
      if (!pieces[i].wrapped) continue;
      const bool turns = j && j->surface_moves[wraps[i]->surface.index()];
      out.push_back({pieces[i].tangent_a, turns, wraps[i]->surface.value});
      out.push_back({pieces[i].tangent_b, turns, wraps[i]->surface.value});
    }
  }
  out.push_back({b, turns_node(e.path[k + 1])});
  return out;
}

}  // namespace

double path_length(const ir::Model& m, std::span<const ir::Vec3> x, ir::ElementId id) {
  const ir::Element& e = m.element(id);
  double l = 0;
  for (size_t k = 0; k + 1 < e.path.size(); ++k) {
    const Vector3d a = vec(x[e.path[k].index()]), b = vec(x[e.path[k + 1].index()]);
    const auto wraps = wraps_of(e, k);
    if (wraps.empty()) {
      l += (b - a).norm();
      continue;
    }
    std::vector<Obstacle> obstacles;
    for (const ir::Wrap* w : wraps) obstacles.push_back(place(m, x, *w));
    std::vector<SegmentGeometry> pieces(obstacles.size());
    l += wrap_sequence(a, b, obstacles, pieces).length;
  }
  return l;
}

namespace {

/// The corner points of every segment of element `id` (segment_points, in path order).
using ElementPoints = std::vector<std::vector<PathPoint>>;

ElementPoints element_points(const ir::Model& m, std::span<const ir::Vec3> x, ir::ElementId id,
                             const Joint& j) {
  const ir::Element& e = m.element(id);
  ElementPoints out;
  for (size_t k = 0; k + 1 < e.path.size(); ++k) out.push_back(segment_points(m, x, e, k, &j));
  return out;
}

/// dL/dtheta from the corner points: each straight part's direction dotted with the change of
/// its ends' rigid-turn velocities about unit axis w through c.
double rate_of(const ElementPoints& segments, const Vector3d& c, const Vector3d& w) {
  const auto velocity = [&](const PathPoint& q) {
    return q.turns ? Vector3d(w.cross(q.p - c)) : Vector3d::Zero();
  };
  double rate = 0;
  for (const std::vector<PathPoint>& pts : segments)
    for (size_t i = 0; i + 1 < pts.size(); i += 2) {  // straight parts: (0,1), (2,3), ...
      const Vector3d d = pts[i + 1].p - pts[i].p;
      if (d.norm() == 0) continue;  // an end on its surface: no straight part
      rate += d.normalized().dot(velocity(pts[i + 1]) - velocity(pts[i]));
    }
  return rate;
}

bool crosses_at(const ElementPoints& segments) {
  bool turns = false, stays = false;
  for (const std::vector<PathPoint>& pts : segments)
    for (const PathPoint& q : pts) (q.turns ? turns : stays) = true;
  return turns && stays;
}

}  // namespace

double length_rate(const ir::Model& m, std::span<const ir::Vec3> x, ir::ElementId id,
                   const Joint& j, const ir::Vec3& axis) {
  return rate_of(element_points(m, x, id, j), vec(x[j.node.index()]), vec(axis));
}

bool crosses(const ir::Model& m, std::span<const ir::Vec3> x, ir::ElementId id, const Joint& j) {
  return crosses_at(element_points(m, x, id, j));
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
  for (const std::vector<PathPoint>& pts : segments)
    for (size_t i = 1; i + 2 < pts.size(); i += 2) {  // arcs: (1,2), (3,4), ...
      const ir::Surface& s = m.surface(ir::SurfaceId(pts[i].surface));
      if (s.anchor_a || s.anchor_b || !pts[i].turns) continue;
      const Vector3d arm = (pts[i].p - c).cross(pull(pts[i].p, pts[i - 1].p)) +
                           (pts[i + 1].p - c).cross(pull(pts[i + 1].p, pts[i + 2].p));
      moment -= arm.dot(axis);
    }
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
double node_moment(const ir::Model& m, const CaseResult& c, const ir::LoadCase* lc, const Joint& j,
                   const Vector3d& axis) {
  const Vector3d centre = vec(c.nodes[j.node.index()].position);
  std::vector<Vector3d> force(m.nodes.size(), Vector3d::Zero());
  if (lc)
    for (const ir::PointLoad& l : lc->loads) force[l.node.index()] += vec(l.force);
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
  for (size_t ji = 0; ji < out.joints.size(); ++ji) {
    const Joint& j = out.joints[ji];
    const Vector3d c = vec(x[j.node.index()]);
    // Each element's wrapped path is placed once per joint and serves every axis.
    std::vector<ElementPoints> points(m.elements.size());
    std::vector<ir::ElementId> crossing;
    for (size_t i = 0; i < m.elements.size(); ++i) {
      const ir::ElementId id(static_cast<int32_t>(i));
      points[i] = element_points(m, x, id, j);
      if (crosses_at(points[i])) crossing.push_back(id);
    }
    for (size_t ai = 0; ai < j.axes.size(); ++ai) {
      const Vector3d axis = vec(j.axes[ai].axis);
      JointTorque t{ji, ai, 0, node_moment(m, c_result, lc, j, axis)};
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
