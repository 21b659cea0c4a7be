// The joints of a model and what turns with each: find_joints (runtime/arms.hpp).
// Which side a part is on (docs/physics.md, "Moment arms"):
// 1. skeleton bones (bones of a connected chain that has a joint): the bones reachable from the
//    joint's distal bone without passing through the joint node turn; their end nodes too;
// 2. any other bone turns with the skeleton bone nearest to its midpoint, its path nodes too;
// 3. an insertion turns with its bone;
// 4. a grounded node off the bones stays with the side the ground holds, when the ground
//    holds only one side (a grounded skeleton node other than the joint's on it);
// 5. any other node turns with the skeleton bone nearest to it (distance to the bone's line
//    segment at the solved positions; a tie goes to the bone first in element order): via
//    points and network nodes are taken as fixed in the frame of the nearest bone;
// 6. an anchored surface turns with its anchor (a cylinder with either anchor that is not the
//    joint node); a fixed surface (the ground holds it) stays with the side the ground holds
//    as in 4, else turns with the skeleton bone nearest to its centre (a joint's sphere,
//    centred between two bones, with the first of them).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "runtime/arms.hpp"

namespace sinew::runtime {
namespace {

using Eigen::Vector3d;

/// |n x v| below which a declared flexion axis n is taken as along the distal bone v (unusable:
/// it would leave no abduction axis), and the derived axis is used instead.
constexpr double kParallel = 1e-6;

Vector3d vec(const ir::Vec3& v) { return {v[0], v[1], v[2]}; }
ir::Vec3 arr(const Vector3d& v) { return {v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}; }  // no -0

bool is_bar(const ir::Element& e) {
  return e.kind == ir::ElementKind::bone && e.path.size() >= 2 && e.path.front() != e.path.back();
}

ir::NodeId other_end(const ir::Element& bone, ir::NodeId joint) {
  return bone.path.front() == joint ? bone.path.back() : bone.path.front();
}

/// The bars (bones with distinct ends) ending at each node, in element order: node k's are
/// bars[start[k], start[k + 1]) (flat, so that a Result's find_joints allocates O(1) times).
struct BarsAt {
  std::vector<uint32_t> start;
  std::vector<size_t> bars;
  std::span<const size_t> of(size_t node) const {
    return {bars.data() + start[node], bars.data() + start[node + 1]};
  }
};

BarsAt bars_at(const ir::Model& m) {
  BarsAt out;
  out.start.assign(m.nodes.size() + 1, 0);
  for (const ir::Element& e : m.elements)
    if (is_bar(e))
      for (ir::NodeId end : {e.path.front(), e.path.back()}) ++out.start[end.index() + 1];
  for (size_t k = 0; k < m.nodes.size(); ++k) out.start[k + 1] += out.start[k];
  out.bars.resize(out.start.back());
  std::vector<uint32_t> next(out.start.begin(), out.start.end() - 1);
  for (size_t i = 0; i < m.elements.size(); ++i)
    if (is_bar(m.elements[i]))
      for (ir::NodeId end : {m.elements[i].path.front(), m.elements[i].path.back()})
        out.bars[next[end.index()]++] = i;
  return out;
}

/// Bars reachable from `start` through shared end nodes, never through node `cut`, into
/// `seen` (one flag per element); `todo` is scratch.
void reachable(const ir::Model& m, const BarsAt& at, size_t start, int32_t cut,
               std::vector<bool>& seen, std::vector<size_t>& todo) {
  seen.assign(m.elements.size(), false);
  todo.assign(1, start);
  seen[start] = true;
  while (!todo.empty()) {
    const ir::Element& e = m.elements[todo.back()];
    todo.pop_back();
    for (ir::NodeId end : {e.path.front(), e.path.back()}) {
      if (end.value == cut) continue;
      for (size_t next : at.of(end.index()))
        if (!seen[next]) seen[next] = true, todo.push_back(next);
    }
  }
}

double segment_distance(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

/// The skeleton bar nearest to point p (its line segment at positions x); of bars equally
/// near (within rounding: a node beside a joint), the first in element order.
size_t nearest_bar(const ir::Model& m, std::span<const ir::Vec3> x,
                   const std::vector<size_t>& skeleton, const Vector3d& p) {
  size_t best = skeleton.front();
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t i : skeleton) {
    const ir::Element& e = m.elements[i];
    const double d =
        segment_distance(p, vec(x[e.path.front().index()]), vec(x[e.path.back().index()]));
    if (d < best_d - 1e-9 * (1 + d)) best_d = d, best = i;  // a tie keeps the earlier bone
  }
  return best;
}

/// Per node and surface: does it turn with the joint (distal bars `moving`)?
void assign_sides(const ir::Model& m, std::span<const ir::Vec3> x,
                  const std::vector<size_t>& skeleton, const std::vector<bool>& moving, Joint& j) {
  const size_t n = m.nodes.size();
  std::vector<int> side(n, -1);  // -1 unknown, 0 stays, 1 turns
  for (size_t i : skeleton)
    for (ir::NodeId end : {m.elements[i].path.front(), m.elements[i].path.back()})
      if (side[end.index()] != 1) side[end.index()] = moving[i] ? 1 : 0;
  side[j.node.index()] = 0;  // on the axis: it does not move either way
  std::vector<int> bar_side(m.elements.size(), -1);
  for (size_t i : skeleton) bar_side[i] = moving[i] ? 1 : 0;
  for (size_t i = 0; i < m.elements.size(); ++i) {
    const ir::Element& e = m.elements[i];
    if (e.kind != ir::ElementKind::bone || bar_side[i] >= 0) continue;
    Vector3d mid = Vector3d::Zero();
    for (ir::NodeId p : e.path) mid += vec(x[p.index()]);
    mid /= static_cast<double>(e.path.size());
    bar_side[i] = moving[nearest_bar(m, x, skeleton, mid)] ? 1 : 0;
    for (ir::NodeId p : e.path)
      if (side[p.index()] < 0) side[p.index()] = bar_side[i];
  }
  // Which sides the ground holds (a grounded skeleton node other than the joint's).
  bool grounded[2] = {false, false};
  for (size_t k = 0; k < n; ++k)
    if (side[k] >= 0 && k != j.node.index() && m.nodes[k].kind == ir::NodeKind::grounded)
      grounded[side[k]] = true;
  const int ground_side = grounded[0] == grounded[1] ? -1 : (grounded[1] ? 1 : 0);
  for (size_t k = 0; k < n; ++k) {
    if (side[k] >= 0) continue;
    const ir::Node& node = m.nodes[k];
    if (node.kind == ir::NodeKind::insertion && node.bone && bar_side[node.bone->index()] >= 0)
      side[k] = bar_side[node.bone->index()];
    else if (node.kind == ir::NodeKind::grounded && ground_side >= 0)
      side[k] = ground_side;  // held by the ground, as that side's bones are
    else
      side[k] = moving[nearest_bar(m, x, skeleton, vec(x[k]))] ? 1 : 0;
  }
  j.node_moves.assign(n, false);
  for (size_t k = 0; k < n; ++k) j.node_moves[k] = side[k] == 1;
  j.surface_moves.assign(m.surfaces.size(), false);
  for (size_t s = 0; s < m.surfaces.size(); ++s) {
    const ir::Surface& surf = m.surfaces[s];
    if (!surf.anchor_a && !surf.anchor_b) {  // fixed: with the ground, or the nearest bone
      j.surface_moves[s] = ground_side >= 0 ? ground_side == 1
                                            : moving[nearest_bar(m, x, skeleton, vec(surf.center))];
      continue;
    }
    for (const auto& anchor : {surf.anchor_a, surf.anchor_b})
      if (anchor && j.node_moves[anchor->index()]) j.surface_moves[s] = true;
  }
}

/// A unit normal of the plane of the skeleton's bends, for a joint whose bones are in line:
/// the first other joint that bends, else the world axis least parallel to v, made normal.
Vector3d fallback_flexion(const std::vector<Vector3d>& bends, const Vector3d& v) {
  for (const Vector3d& n : bends)
    if (n.norm() > 0) return n;
  Vector3d e = Vector3d::UnitX();
  for (int k = 1; k < 3; ++k)
    if (std::abs(v[k]) < std::abs(e.dot(v))) e = Vector3d::Unit(k);
  return (e - e.dot(v) * v).normalized();
}

/// Unit u x v of the bones' directions at the joint (into it, out of it); zero when in line.
Vector3d bend_normal(const Vector3d& u, const Vector3d& v) {
  const Vector3d n = u.cross(v);
  return n.norm() > 1e-9 ? Vector3d(n.normalized()) : Vector3d::Zero();
}

}  // namespace

std::vector<Joint> find_joints(const ir::Model& m, std::span<const ir::Vec3> x) {
  const BarsAt at = bars_at(m);
  std::vector<Joint> joints;
  std::vector<Vector3d> bends, distal_dir;
  for (size_t k = 0; k < m.nodes.size(); ++k) {
    const std::span<const size_t> bars = at.of(k);
    if (bars.size() != 2) continue;
    const int32_t node = static_cast<int32_t>(k);
    Joint j;
    j.node = ir::NodeId(node);
    j.proximal = ir::ElementId(static_cast<int32_t>(bars[0]));
    j.distal = ir::ElementId(static_cast<int32_t>(bars[1]));
    j.hinge = m.nodes[static_cast<size_t>(node)].kind == ir::NodeKind::hinge;
    const Vector3d c = vec(x[static_cast<size_t>(node)]);
    const Vector3d u = (c - vec(x[other_end(m.elements[bars[0]], j.node).index()])).normalized();
    const Vector3d v = (vec(x[other_end(m.elements[bars[1]], j.node).index()]) - c).normalized();
    joints.push_back(std::move(j));
    bends.push_back(bend_normal(u, v));
    distal_dir.push_back(v);
  }
  std::vector<size_t> skeleton;  // bars of chains that have a joint
  std::vector<bool> in_skeleton(m.elements.size(), false), chain, moving;
  std::vector<size_t> todo;
  for (const Joint& j : joints)
    for (size_t i : {j.proximal.index(), j.distal.index()}) {
      if (in_skeleton[i]) continue;
      reachable(m, at, i, -1, chain, todo);
      for (size_t k = 0; k < chain.size(); ++k)
        if (chain[k] && !in_skeleton[k]) in_skeleton[k] = true, skeleton.push_back(k);
    }
  std::vector<Joint> out;
  out.reserve(joints.size());
  for (size_t k = 0; k < joints.size(); ++k) {
    Joint& j = joints[k];
    reachable(m, at, j.distal.index(), j.node.value, moving, todo);
    if (moving[j.proximal.index()]) continue;  // a closed loop: no distal side
    assign_sides(m, x, skeleton, moving, j);
    const Vector3d v = distal_dir[k];
    Vector3d flex = bends[k].norm() > 0 ? bends[k] : fallback_flexion(bends, v);
    const ir::Node& node = m.nodes[j.node.index()];
    if (j.hinge && vec(node.axis).norm() > 0) {
      const Vector3d given = vec(node.axis).normalized();
      flex = given.dot(flex) < 0 ? Vector3d(-given) : given;  // positive = flexion
    } else if (const Vector3d given = vec(node.flexion);
               given.norm() > 0 && given.cross(v).norm() > kParallel) {
      // declared (`flexion=`), signed like a hinge's axis when the bones bend
      flex = bends[k].norm() > 0 && given.dot(bends[k]) < 0 ? Vector3d(-given) : given;
    }
    j.axes.reserve(j.hinge ? 1 : 3);
    j.axes.push_back({"flexion", arr(flex)});
    if (!j.hinge) {
      j.axes.push_back({"abduction", arr(v.cross(flex).normalized())});
      j.axes.push_back({"rotation", arr(v)});
    }
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace sinew::runtime
