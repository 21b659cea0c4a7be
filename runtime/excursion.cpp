#include "runtime/excursion.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sinew::runtime {
namespace {

using Eigen::Vector3d;

Vector3d vec(const ir::Vec3& v) { return {v[0], v[1], v[2]}; }
ir::Vec3 arr(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }

ir::NodeId other_end(const ir::Element& bone, ir::NodeId joint) {
  return bone.path.front() == joint ? bone.path.back() : bone.path.front();
}

/// The model and positions turned by `angle` (rad) about `axis` through the joint: the nodes
/// and the fixed surfaces that turn with it (anchored ones follow their nodes).
std::vector<ir::Vec3> turned(ir::Model& m, std::span<const ir::Vec3> x, const Joint& j,
                             const Vector3d& axis, double angle) {
  const Vector3d c = vec(x[j.node.index()]);
  const Eigen::AngleAxisd rot(angle, axis);
  std::vector<ir::Vec3> out(x.begin(), x.end());
  for (size_t k = 0; k < out.size(); ++k)
    if (j.node_moves[k]) out[k] = arr(c + rot * (vec(x[k]) - c));
  for (size_t s = 0; s < m.surfaces.size(); ++s) {
    ir::Surface& surf = m.surfaces[s];
    if (surf.anchor_a || surf.anchor_b || !j.surface_moves[s]) continue;
    surf.center = arr(c + rot * (vec(surf.center) - c));
    surf.axis = arr(rot * vec(surf.axis));
  }
  return out;
}

}  // namespace

double flexion_angle(const ir::Model& m, std::span<const ir::Vec3> x, const Joint& j) {
  const Vector3d c = vec(x[j.node.index()]);
  const Vector3d u = c - vec(x[other_end(m.element(j.proximal), j.node).index()]);
  const Vector3d v = vec(x[other_end(m.element(j.distal), j.node).index()]) - c;
  if (u.norm() == 0 || v.norm() == 0) return 0;
  return std::acos(std::clamp(u.normalized().dot(v.normalized()), -1.0, 1.0));
}

std::vector<ExcursionRow> excursion_sweep(const ir::Model& m, std::span<const ir::Vec3> x,
                                          const Joint& j, std::span<const double> flexions) {
  std::vector<ir::ElementId> crossing;
  for (size_t i = 0; i < m.elements.size(); ++i) {
    const ir::ElementId id(static_cast<int32_t>(i));
    if (m.element(id).kind != ir::ElementKind::bone && crosses(m, x, id, j)) crossing.push_back(id);
  }
  const double now = flexion_angle(m, x, j);
  const ir::Vec3 axis = j.axes.front().axis;
  std::vector<ExcursionRow> rows;
  std::vector<double> first;
  for (double flexion : flexions) {
    ir::Model copy = m;
    const std::vector<ir::Vec3> xt = turned(copy, x, j, vec(axis), flexion - now);
    for (size_t k = 0; k < crossing.size(); ++k) {
      ExcursionRow row{flexion,
                       crossing[k],
                       path_length(copy, xt, crossing[k]),
                       0,
                       -length_rate(copy, xt, crossing[k], j, axis),
                       std::nullopt,
                       false,
                       true};
      if (first.size() < crossing.size()) first.push_back(row.length);
      row.excursion = row.length - first[k];
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace sinew::runtime
