// The exact moment arm (runtime/arms.hpp) against central finite differences of the wrapped
// path length, on a family of random skeletons: three bones in 3D (two ball joints, three
// axes each), strands with via points over fixed spheres (which ride on the bone nearest
// their centre), a sphere anchored at a joint and a cylinder anchored to a bone, single wraps
// and sequences of two surfaces.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "runtime/arms.hpp"
#include "test/runtime/build.hpp"

namespace sinew::test {
namespace {

using Eigen::Vector3d;

Vector3d vec(const ir::Vec3& v) { return {v[0], v[1], v[2]}; }
ir::Vec3 arr(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }

struct Random {
  std::mt19937 gen;
  explicit Random(unsigned seed) : gen(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<>(a, b)(gen); }
  Vector3d direction() {
    std::normal_distribution<> n;
    return Vector3d(n(gen), n(gen), n(gen)).normalized();
  }
};

/// A point near bone a -> b: at fraction t, `off` mm out in a random direction normal to it.
Vector3d near_bone(Random& r, const Vector3d& a, const Vector3d& b, double off) {
  const Vector3d d = (b - a).normalized();
  Vector3d n = r.direction();
  n = (n - n.dot(d) * d).normalized();
  return a + r.uniform(0.3, 0.8) * (b - a) + off * n;
}

/// Is p clear of every surface (by 0.5 mm)? Surfaces placed at the start positions.
bool clear(const ir::Model& m, const Vector3d& p) {
  for (const auto& s : m.surfaces) {
    Vector3d c = vec(s.center), axis = vec(s.axis);
    if (s.anchor_a) c = vec(m.node(*s.anchor_a).position);
    if (s.anchor_a && s.anchor_b) axis = (vec(m.node(*s.anchor_b).position) - c).normalized();
    Vector3d d = p - c;
    if (s.kind == ir::SurfaceKind::cylinder) d -= d.dot(axis) * axis;
    if (d.norm() < s.radius + 0.5) return false;
  }
  return true;
}

/// Three bones J0 -> J1 -> J2 -> J3 bent in 3D, four surfaces, `strands` random strands.
ir::Model random_model(Random& r, int strands) {
  Builder b;
  std::vector<Vector3d> j{Vector3d(-50, 0, 0), Vector3d::Zero()};
  Vector3d dir = Vector3d::UnitX();
  for (int k = 0; k < 2; ++k) {
    dir = (dir + r.uniform(0.4, 1.2) * r.direction()).normalized();
    j.push_back(j.back() + r.uniform(30, 50) * dir);
  }
  std::vector<ir::NodeId> jn;
  for (size_t k = 0; k < j.size(); ++k) jn.push_back(b.ground("J" + std::to_string(k), arr(j[k])));
  for (size_t k = 0; k + 1 < jn.size(); ++k) b.bone("B" + std::to_string(k), jn[k], jn[k + 1]);
  b.surface(ir::SurfaceKind::sphere, arr(j[1] + r.uniform(0, 2) * r.direction()), r.uniform(4, 7));
  b.surface(ir::SurfaceKind::sphere, {0, 0, 0}, r.uniform(3, 5));
  b.m.surfaces.back().anchor_a = jn[2];
  b.surface(ir::SurfaceKind::cylinder, {0, 0, 0}, r.uniform(3, 5));
  b.m.surfaces.back().anchor_a = jn[1];
  b.m.surfaces.back().anchor_b = jn[2];
  b.surface(ir::SurfaceKind::sphere, arr(j[2] + Vector3d(0, 0, r.uniform(5, 9))), 3);
  for (int s = 0; s < strands; ++s) {
    std::vector<ir::NodeId> path;
    const int n = 2 + static_cast<int>(r.uniform(0, 2.99));  // 2..4 path nodes
    size_t bone = static_cast<size_t>(r.uniform(0, 1.99));
    for (int k = 0; k < n; ++k, bone = std::min<size_t>(bone + 1, 2)) {
      Vector3d p;
      do p = near_bone(r, j[bone], j[bone + 1], r.uniform(9, 14));
      while (!clear(b.m, p));
      path.push_back(b.ground("S" + std::to_string(s) + "_" + std::to_string(k), arr(p)));
    }
    b.tendon("T" + std::to_string(s), path);
    auto& e = b.m.elements.back();
    for (uint32_t k = 0; k + 1 < path.size(); ++k) {
      const int pick = static_cast<int>(r.uniform(0, 5.99));
      const auto side = static_cast<int8_t>(r.uniform(0, 1.99) < 1 ? 0 : 1);
      if (pick < 4) e.wraps.push_back({k, ir::SurfaceId(pick), side});
      if (pick == 4) {  // a sequence: the joint sphere, then the bone's cylinder
        e.wraps.push_back({k, ir::SurfaceId(0), 0});
        e.wraps.push_back({k, ir::SurfaceId(2), side});
      }
    }
  }
  return b.m;
}

/// The model turned about `axis` through the joint by `angle`: the nodes that turn (returned
/// positions) and the fixed surfaces that turn (centre and axis, in the copy `m`).
std::vector<ir::Vec3> turned(ir::Model& m, const runtime::Joint& j, const ir::Vec3& axis,
                             double angle) {
  const Vector3d c = vec(m.node(j.node).position);
  const Eigen::AngleAxisd rot(angle, vec(axis));
  std::vector<ir::Vec3> x;
  for (size_t k = 0; k < m.nodes.size(); ++k) {
    const Vector3d p = vec(m.nodes[k].position);
    x.push_back(j.node_moves[k] ? arr(c + rot * (p - c)) : m.nodes[k].position);
  }
  for (size_t s = 0; s < m.surfaces.size(); ++s) {
    ir::Surface& surf = m.surfaces[s];
    if (surf.anchor_a || !j.surface_moves[s]) continue;
    surf.center = arr(c + rot * (vec(surf.center) - c));
    surf.axis = arr(rot * vec(surf.axis));
  }
  return x;
}

/// dL/dtheta of element e by central differences (h rad).
double central_difference(const ir::Model& m, const runtime::Joint& j, const ir::Vec3& axis,
                          ir::ElementId e, double h) {
  ir::Model plus = m, minus = m;
  const auto xp = turned(plus, j, axis, h), xm = turned(minus, j, axis, -h);
  return (runtime::path_length(plus, xp, e) - runtime::path_length(minus, xm, e)) / (2 * h);
}

}  // namespace

TEST_CASE("moment arms equal central differences of the wrapped length on random skeletons",
          "[runtime][arms][property]") {
  int compared = 0, wrapped = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    Random r(seed);
    const ir::Model m = random_model(r, 6);
    std::vector<ir::Vec3> x;
    for (const auto& n : m.nodes) x.push_back(n.position);
    const auto joints = runtime::find_joints(m, x);
    REQUIRE(joints.size() == 2);
    for (const auto& j : joints) {
      REQUIRE(j.axes.size() == 3);
      for (size_t i = 0; i < m.elements.size(); ++i) {
        const ir::ElementId e(static_cast<int32_t>(i));
        if (m.element(e).kind == ir::ElementKind::bone || !runtime::crosses(m, x, e, j)) continue;
        for (const auto& axis : j.axes) {
          const double fd = central_difference(m, j, axis.axis, e, 1e-5);
          const double exact = runtime::length_rate(m, x, e, j, axis.axis);
          INFO("seed " << seed << " element " << m.element(e).name << " joint "
                       << m.node(j.node).name << " axis " << axis.name);
          CHECK(exact == Approx(fd).epsilon(1e-6).margin(1e-6));
          ++compared;
        }
        wrapped += m.element(e).wraps.empty() ? 0 : 1;
      }
    }
  }
  CHECK(compared > 300);
  CHECK(wrapped > 50);
}

}  // namespace sinew::test
