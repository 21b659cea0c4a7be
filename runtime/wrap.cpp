#include "runtime/wrap.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace sinew::runtime {
namespace {

using Eigen::Vector3d;

Vector3d unit_or_zero(const Vector3d& v) {
  const double n = v.norm();
  return n > 0 ? Vector3d(v / n) : Vector3d::Zero();
}

/// Any unit vector normal to unit `v`.
Vector3d any_normal(const Vector3d& v) {
  const Vector3d helper = std::abs(v.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  return v.cross(helper).normalized();
}

/// Finishes a wrapped segment from its tangent points.
SegmentGeometry wrapped(const Vector3d& a, const Vector3d& b, const Vector3d& ta,
                        const Vector3d& tb, double length, double angle) {
  SegmentGeometry g;
  g.wrapped = true;
  g.length = length;
  g.angle = angle;
  g.tangent_a = ta;
  g.tangent_b = tb;
  g.straight_a = (ta - a).norm();
  g.straight_b = (tb - b).norm();
  g.dir_a = unit_or_zero(ta - a);
  g.dir_b = unit_or_zero(tb - b);
  return g;
}

}  // namespace

SegmentGeometry straight_segment(const Vector3d& a, const Vector3d& b) {
  SegmentGeometry g;
  g.length = (b - a).norm();
  g.dir_a = unit_or_zero(b - a);
  g.dir_b = -g.dir_a;
  g.straight_a = g.straight_b = g.length;
  g.tangent_a = a;
  g.tangent_b = b;
  return g;
}

SegmentGeometry sphere_segment(const Vector3d& a, const Vector3d& b, const Vector3d& c, double r) {
  const Vector3d pa = a - c, pb = b - c;
  const double da = pa.norm(), db = pb.norm();
  if (r <= 0 || da <= r || db <= r) return straight_segment(a, b);
  const Vector3d e1 = pa / da;
  Vector3d normal = pa.cross(pb);
  if (normal.norm() < 1e-12 * da * db) {
    if (pa.dot(pb) > 0) return straight_segment(a, b);  // same ray from the centre
    normal = any_normal(e1);  // opposite sides: every great circle is shortest, pick one
  }
  normal.normalize();
  const Vector3d e2 = normal.cross(e1);
  const double theta = std::atan2(pb.dot(e2), pb.dot(e1));  // in [0, pi]
  const double alpha_a = std::acos(r / da), alpha_b = std::acos(r / db);
  const double phi = theta - alpha_a - alpha_b;
  if (phi <= 0) return straight_segment(a, b);
  const Vector3d ta = c + r * (std::cos(alpha_a) * e1 + std::sin(alpha_a) * e2);
  const double beta = theta - alpha_b;
  const Vector3d tb = c + r * (std::cos(beta) * e1 + std::sin(beta) * e2);
  const double length = std::sqrt(da * da - r * r) + std::sqrt(db * db - r * r) + r * phi;
  return wrapped(a, b, ta, tb, length, phi);
}

SegmentGeometry cylinder_segment(const Vector3d& a, const Vector3d& b, const Vector3d& c,
                                 const Vector3d& axis, double r, int side) {
  const Vector3d pa = a - c, pb = b - c;
  const double ha = pa.dot(axis), hb = pb.dot(axis);
  const Vector3d qa = pa - ha * axis, qb = pb - hb * axis;  // parts normal to the axis
  const double da = qa.norm(), db = qb.norm();
  if (r <= 0 || da <= r || db <= r) return straight_segment(a, b);
  const Vector3d e1 = qa / da, e2 = axis.cross(e1);
  const double beta = std::atan2(qb.dot(e2), qb.dot(e1));  // (-pi, pi], positive sense
  constexpr double kTwoPi = 2 * std::numbers::pi;
  double sense = side > 0 ? 1.0 : side < 0 ? -1.0 : (beta >= 0 ? 1.0 : -1.0);
  double theta = sense * beta;  // angle travelled from a to b in the chosen sense
  if (theta < 0) theta += kTwoPi;
  const double alpha_a = std::acos(r / da), alpha_b = std::acos(r / db);
  const double phi = theta - alpha_a - alpha_b;
  if (phi <= 0) return straight_segment(a, b);  // the straight line passes on that side
  // Unrolled, the straight parts and the helix are one straight line of slope h / L2.
  const double sa = std::sqrt(da * da - r * r), sb = std::sqrt(db * db - r * r);
  const double plane_length = sa + sb + r * phi, h = hb - ha;
  const double length = std::sqrt(plane_length * plane_length + h * h);
  const auto on_circle = [&](double ang) {
    return Vector3d(r * (std::cos(ang) * e1 + sense * std::sin(ang) * e2));
  };
  const Vector3d ta = c + on_circle(alpha_a) + (ha + h * sa / plane_length) * axis;
  const Vector3d tb = c + on_circle(theta - alpha_b) + (hb - h * sb / plane_length) * axis;
  SegmentGeometry g = wrapped(a, b, ta, tb, length, phi);
  g.axis = axis;
  g.plane_length = plane_length;
  g.plane_a = sa;
  g.plane_b = sb;
  return g;
}

// l = sqrt(L2^2 + h^2) with h = (b - a) . u and L2 = s_a + s_b + r phi in the cross-section,
// where dL2/da = -w_a (unit, toward the tangent point), d2L2/da2 = (P - w_a w_a^T) / s_a
// (P = I - u u^T) and d2L2/dadb = 0; then d2l = (grad L2 grad L2^T + grad h grad h^T +
// L2 d2L2 - grad l grad l^T) / l.
bool cylinder_length_hessian(const SegmentGeometry& g, Eigen::Matrix3d& aa, Eigen::Matrix3d& bb,
                             Eigen::Matrix3d& ab) {
  if (!g.wrapped || g.axis.squaredNorm() == 0 || g.length <= 0 || g.plane_a <= 0 || g.plane_b <= 0)
    return false;
  const Vector3d& u = g.axis;
  const Vector3d wa = unit_or_zero(g.dir_a - g.dir_a.dot(u) * u);
  const Vector3d wb = unit_or_zero(g.dir_b - g.dir_b.dot(u) * u);
  const Eigen::Matrix3d p = Eigen::Matrix3d::Identity() - u * u.transpose();
  const Eigen::Matrix3d uu = u * u.transpose();
  const double inv = 1 / g.length;
  aa = inv * (wa * wa.transpose() + uu + g.plane_length / g.plane_a * (p - wa * wa.transpose()) -
              g.dir_a * g.dir_a.transpose());
  bb = inv * (wb * wb.transpose() + uu + g.plane_length / g.plane_b * (p - wb * wb.transpose()) -
              g.dir_b * g.dir_b.transpose());
  ab = inv * (wa * wb.transpose() - uu - g.dir_a * g.dir_b.transpose());
  return true;
}

}  // namespace sinew::runtime
