#include "lint/wrap_tangents.hpp"

#include <numbers>

#include "lint/vec3.hpp"

namespace sinew::lint {
namespace {

using namespace vec;

// A unit vector normal to unit v.
Vec3 any_normal(const Vec3& v) {
  Vec3 helper = std::abs(v[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  return *unit(cross(v, helper));
}

std::optional<WrapTangents> over_sphere(const Vec3& a, const Vec3& b, const Vec3& c, double r,
                                        int side) {
  Vec3 pa = sub(a, c), pb = sub(b, c);
  double da = norm(pa), db = norm(pb);
  if (r <= 0 || da <= r || db <= r) return std::nullopt;
  Vec3 e1 = scale(pa, 1 / da);
  Vec3 normal = cross(pa, pb);
  if (norm(normal) < 1e-12 * da * db) {
    if (dot(pa, pb) > 0) return std::nullopt;  // the same ray from the centre
    normal = any_normal(e1);  // opposite sides: every great circle is shortest, pick one
  }
  // Side -1: the long way round, the negative sense about (a - c) x (b - c).
  Vec3 e2 = scale(cross(scale(normal, 1 / norm(normal)), e1), side < 0 ? -1.0 : 1.0);
  double theta = std::atan2(dot(pb, e2), dot(pb, e1));
  if (theta < 0) theta += 2 * std::numbers::pi;
  double alpha_a = std::acos(r / da), alpha_b = std::acos(r / db);
  if (theta - alpha_a - alpha_b <= 0) return std::nullopt;
  auto on_circle = [&](double ang) {
    return add(c, scale(add(scale(e1, std::cos(ang)), scale(e2, std::sin(ang))), r));
  };
  return WrapTangents{on_circle(alpha_a), on_circle(theta - alpha_b)};
}

std::optional<WrapTangents> over_cylinder(const Vec3& a, const Vec3& b, const Vec3& c,
                                          const Vec3& axis, double r, int side) {
  Vec3 pa = sub(a, c), pb = sub(b, c);
  double ha = dot(pa, axis), hb = dot(pb, axis);
  Vec3 qa = sub(pa, scale(axis, ha)), qb = sub(pb, scale(axis, hb));
  double da = norm(qa), db = norm(qb);
  if (r <= 0 || da <= r || db <= r) return std::nullopt;
  Vec3 e1 = scale(qa, 1 / da), e2 = cross(axis, e1);
  double beta = std::atan2(dot(qb, e2), dot(qb, e1));
  double sense = side > 0 ? 1.0 : side < 0 ? -1.0 : (beta >= 0 ? 1.0 : -1.0);
  double theta = sense * beta;
  if (theta < 0) theta += 2 * std::numbers::pi;
  double alpha_a = std::acos(r / da), alpha_b = std::acos(r / db);
  double phi = theta - alpha_a - alpha_b;
  if (phi <= 0) return std::nullopt;
  double sa = std::sqrt(da * da - r * r), sb = std::sqrt(db * db - r * r);
  double plane = sa + sb + r * phi, h = hb - ha;
  auto on_circle = [&](double ang, double height) {
    Vec3 radial = add(scale(e1, std::cos(ang)), scale(e2, sense * std::sin(ang)));
    return add(c, add(scale(radial, r), scale(axis, height)));
  };
  return WrapTangents{on_circle(alpha_a, ha + h * sa / plane),
                      on_circle(theta - alpha_b, hb - h * sb / plane)};
}

}  // namespace

std::optional<WrapTangents> wrap_tangents(const ir::Model& m, const ir::Surface& s, int side,
                                          const ir::Vec3& a, const ir::Vec3& b) {
  Vec3 c = s.anchor_a ? m.node(*s.anchor_a).position : s.center;
  if (s.kind == ir::SurfaceKind::sphere) return over_sphere(a, b, c, s.radius, side);
  Vec3 axis_dir = s.axis;
  if (s.anchor_a && s.anchor_b) axis_dir = sub(m.node(*s.anchor_b).position, c);
  auto axis = unit(axis_dir);
  if (!axis) return std::nullopt;
  return over_cylinder(a, b, c, *axis, s.radius, side);
}

}  // namespace sinew::lint
