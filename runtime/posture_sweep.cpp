#include "runtime/posture_sweep.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sinew::runtime {
namespace {

using Eigen::Vector3d;

Vector3d vec(const ir::Vec3& v) { return {v[0], v[1], v[2]}; }
ir::Vec3 arr(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// A rigid rotation by `angle` (rad) about the unit `axis` through `centre` (mm).
struct Turn {
  Vector3d centre;
  Eigen::AngleAxisd rotation;
  ir::Vec3 point(const ir::Vec3& p) const { return arr(centre + rotation * (vec(p) - centre)); }
  ir::Vec3 direction(const ir::Vec3& d) const { return arr(rotation * vec(d)); }
};

/// Nodes whose place the case fixes: every kind but free (and insertions, which follow their
/// bone), and in mode forces every node a bone touches (runtime/packed.cpp holds them).
std::vector<uint8_t> placed_nodes(const ir::Model& m, std::optional<ir::CaseId> which) {
  std::vector<uint8_t> placed(m.nodes.size(), 0);
  for (size_t k = 0; k < m.nodes.size(); ++k)
    placed[k] = m.nodes[k].kind != ir::NodeKind::free && m.nodes[k].kind != ir::NodeKind::insertion;
  if (which && m.cases[which->index()].mode == ir::ProblemMode::forces)
    for (const ir::Element& e : m.elements)
      if (e.kind == ir::ElementKind::bone)
        for (ir::NodeId n : e.path) placed[n.index()] = 1;
  return placed;
}

/// `model` at a posture: the placed nodes, hinge / slider directions and fixed surfaces of the
/// distal side turned by `total` from where `model` has them; every free node starts at `start`.
ir::Model posed(const ir::Model& model, const Joint& j, const std::vector<uint8_t>& placed,
                const Turn& total, std::span<const ir::Vec3> start) {
  ir::Model m = model;
  for (size_t k = 0; k < m.nodes.size(); ++k) {
    ir::Node& n = m.nodes[k];
    if (!placed[k]) {
      n.position = start[k];
    } else if (j.node_moves[k]) {
      n.position = total.point(n.position);
      n.axis = total.direction(n.axis);  // a zero axis (derived from the links) stays zero
    }
  }
  for (size_t s = 0; s < m.surfaces.size(); ++s) {
    ir::Surface& surf = m.surfaces[s];
    if (surf.anchor_a || surf.anchor_b || !j.surface_moves[s]) continue;
    surf.center = total.point(surf.center);
    surf.axis = total.direction(surf.axis);
  }
  return m;
}

/// rad, the signed flexion of `j` at x: the angle from its proximal bone's direction (into the
/// joint) to its distal bone's (out of it), positive about the unit flexion `axis`.
double signed_flexion(const ir::Model& m, std::span<const ir::Vec3> x, const Joint& j,
                      const Vector3d& axis) {
  const auto far_end = [&](ir::ElementId bone) {
    const ir::Element& e = m.element(bone);
    return vec(x[(e.path.front() == j.node ? e.path.back() : e.path.front()).index()]);
  };
  const Vector3d c = vec(x[j.node.index()]);
  const Vector3d u = c - far_end(j.proximal), v = far_end(j.distal) - c;
  return std::atan2(u.cross(v).dot(axis), u.dot(v));
}

std::vector<ir::Vec3> positions(const CaseResult& c) {
  std::vector<ir::Vec3> x;
  x.reserve(c.nodes.size());
  for (const auto& n : c.nodes) x.push_back(n.position);
  return x;
}

/// The rows of a held posture: the sweep's strands at the solved positions of `pose`.
std::vector<ExcursionRow> rows_at(const ir::Model& pose, const CaseResult& c, const Joint& j,
                                  const PostureSweep& s, double flexion) {
  const std::vector<ir::Vec3> x = positions(c);
  const auto joints = find_joints(pose, x);
  const auto now = std::find_if(joints.begin(), joints.end(),
                                [&](const Joint& jt) { return jt.node == j.node; });
  const Joint& sides = now != joints.end() ? *now : j;
  std::vector<ExcursionRow> rows;
  for (size_t k = 0; k < s.strands.size(); ++k) {
    const ir::ElementId e = s.strands[k];
    const ElementResult& r = c.elements[e.index()];
    const double arm = s.crosses[k] ? -length_rate(pose, x, e, sides, j.axes.front().axis) : 0.0;
    rows.push_back({flexion, e, path_length(pose, x, e), 0, arm, r.tension, r.slack, s.crosses[k]});
  }
  return rows;
}

}  // namespace

PostureSweep posture_sweep(const ir::Model& model, const CaseResult& solved,
                           std::optional<ir::CaseId> which, const SolverOptions& options,
                           const Joint& joint, std::span<const double> flexions,
                           const PostureVisitor& visit) {
  PostureSweep out;
  const std::vector<ir::Vec3> x0 = positions(solved);
  for (size_t i = 0; i < model.elements.size(); ++i) {
    const ir::ElementId id(static_cast<int32_t>(i));
    if (model.element(id).kind == ir::ElementKind::bone) continue;
    out.strands.push_back(id);
    out.crosses.push_back(crosses(model, x0, id, joint));
  }
  const std::vector<uint8_t> placed = placed_nodes(model, which);
  const Vector3d centre = vec(x0[joint.node.index()]), axis = vec(joint.axes.front().axis);
  const double start_flexion = signed_flexion(model, x0, joint, axis);
  std::vector<ir::Vec3> previous = x0;  // warm start: the last held posture's free nodes
  double previous_flexion = start_flexion;
  std::vector<double> first_lengths;  // mm, at the first posture that held
  for (double flexion : flexions) {
    const Turn step{centre, Eigen::AngleAxisd(flexion - previous_flexion, axis)};
    std::vector<ir::Vec3> start = previous;
    for (size_t k = 0; k < start.size(); ++k)
      if (joint.node_moves[k]) start[k] = step.point(start[k]);
    const Turn total{centre, Eigen::AngleAxisd(flexion - start_flexion, axis)};
    const ir::Model pose = posed(model, joint, placed, total, start);
    const CaseResult result = solve_case(pose, which, options);
    const std::vector<ir::Vec3> x = positions(result);
    Posture p{flexion, signed_flexion(pose, x, joint, axis), result.report, false, {}};
    p.held = p.report.converged() && std::abs(p.solved_flexion - flexion) <= kPostureHeldTolerance;
    if (p.held) {
      p.rows = rows_at(pose, result, joint, out, flexion);
      if (first_lengths.empty())
        for (const ExcursionRow& r : p.rows) first_lengths.push_back(r.length);
      for (size_t k = 0; k < p.rows.size(); ++k)
        p.rows[k].excursion = p.rows[k].length - first_lengths[k];
      previous = x;
      previous_flexion = flexion;
    }
    const bool go_on = !visit || visit(pose, result, p);
    out.postures.push_back(std::move(p));
    if (!go_on) break;
  }
  return out;
}

}  // namespace sinew::runtime
