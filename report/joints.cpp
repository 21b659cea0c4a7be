#include "report/joints.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace sinew::cli {
namespace {

ir::Vec3 minus(const ir::Vec3& a, const ir::Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

/// Degrees between the directions "into the joint along bone 1" and "out of it along bone 2".
double flexion_deg(const ir::Vec3& before, const ir::Vec3& joint, const ir::Vec3& after) {
  const ir::Vec3 u = minus(joint, before), v = minus(after, joint);
  const double nu = std::hypot(u[0], u[1], u[2]), nv = std::hypot(v[0], v[1], v[2]);
  if (nu == 0 || nv == 0) return 0;
  const double c = (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (nu * nv);
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / std::numbers::pi;
}

/// The bone's end other than `joint` (bones are straight: their ends).
ir::NodeId other_end(const ir::Element& bone, ir::NodeId joint) {
  return bone.path.front() == joint ? bone.path.back() : bone.path.front();
}

}  // namespace

std::vector<JointAngle> joint_angles(const ir::Model& model, const runtime::CaseResult& c) {
  std::map<int32_t, std::vector<ir::ElementId>> bones_at;  // node index -> bones ending there
  for (size_t i = 0; i < model.elements.size(); ++i) {
    const ir::Element& e = model.elements[i];
    if (e.kind != ir::ElementKind::bone || e.path.size() < 2 || e.path.front() == e.path.back())
      continue;
    for (ir::NodeId end : {e.path.front(), e.path.back()})
      bones_at[end.value].emplace_back(static_cast<int32_t>(i));
  }
  std::vector<JointAngle> out;
  for (const auto& [node, bones] : bones_at) {
    if (bones.size() != 2) continue;
    const ir::NodeId joint(node);
    const ir::NodeId a = other_end(model.element(bones[0]), joint);
    const ir::NodeId b = other_end(model.element(bones[1]), joint);
    const auto now = [&](ir::NodeId n) {
      return n.index() < c.nodes.size() ? c.nodes[n.index()].position : model.node(n).position;
    };
    JointAngle j;
    j.node = joint;
    j.proximal = bones[0];
    j.distal = bones[1];
    j.angle_deg = flexion_deg(now(a), now(joint), now(b));
    j.start_deg =
        flexion_deg(model.node(a).position, model.node(joint).position, model.node(b).position);
    out.push_back(j);
  }
  return out;
}

}  // namespace sinew::cli
