#include "geometry/tangents.hpp"

#include "geometry/wrap.hpp"

namespace sinew::geometry {
namespace {

Eigen::Vector3d eigen(const Point& p) { return {p[0], p[1], p[2]}; }
Point point(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::optional<TangentPoints> tangents(const SegmentGeometry& g) {
  if (!g.wrapped) return std::nullopt;
  return TangentPoints{point(g.tangent_a), point(g.tangent_b)};
}

}  // namespace

std::optional<TangentPoints> sphere_tangents(const Point& a, const Point& b, const Point& c,
                                             double r, int side) {
  return tangents(sphere_segment(eigen(a), eigen(b), eigen(c), r, side));
}

std::optional<TangentPoints> cylinder_tangents(const Point& a, const Point& b, const Point& c,
                                               const Point& axis, double r, int side) {
  return tangents(cylinder_segment(eigen(a), eigen(b), eigen(c), eigen(axis), r, side));
}

}  // namespace sinew::geometry
