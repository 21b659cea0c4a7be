#include "geometry/wrap.hpp"

#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sinew::geometry {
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

/// Whether a segment with ends at distances da, db (mm) from the centre or axis can wrap a
/// surface of radius r: each end outside, or on it within surface_tolerance when it is a
/// node of the path (`ends`); a point where the path leaves another surface of a sequence
/// must be outside (surfaces that overlap there would switch the piece on and off).
bool wraps_from(double da, double db, double r, Ends ends) {
  if (r <= 0) return false;
  const double floor = r - surface_tolerance(r);
  const bool a_ok = ends.a_is_node ? da >= floor && da > 0 : da > r;
  const bool b_ok = ends.b_is_node ? db >= floor && db > 0 : db > r;
  return a_ok && b_ok;
}

/// The angle (rad) between an end at distance d (mm) and its tangent point, seen from the
/// centre: acos(r / d), 0 for an end on the surface.
double off_tangent(double d, double r) { return d > r ? std::acos(r / d) : 0.0; }

/// The straight part (mm) from an end at distance d to its tangent point: 0 on the surface.
double straight_part(double d, double r) { return d > r ? std::sqrt(d * d - r * r) : 0.0; }

/// An end on the surface is its own tangent point: its direction is the path's there (unit
/// `leave_a` leaving a, `toward_b`: from b's end along the path back toward a), not the
/// (zero or radial) chord to the tangent point, and it has no straight part.
void on_surface_ends(SegmentGeometry& g, double sa, double sb, const Vector3d& leave_a,
                     const Vector3d& toward_b) {
  if (sa <= 0) {
    g.dir_a = leave_a.normalized();
    g.straight_a = 0;
  }
  if (sb <= 0) {
    g.dir_b = toward_b.normalized();
    g.straight_b = 0;
  }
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

SegmentGeometry sphere_segment(const Vector3d& a, const Vector3d& b, const Vector3d& c, double r,
                               int side, Ends ends) {
  const Vector3d pa = a - c, pb = b - c;
  const double da = pa.norm(), db = pb.norm();
  if (!wraps_from(da, db, r, ends)) return straight_segment(a, b);
  const Vector3d e1 = pa / da;
  Vector3d normal = pa.cross(pb);
  if (normal.norm() < 1e-12 * da * db) {
    if (pa.dot(pb) > 0) return straight_segment(a, b);  // same ray: no way round is defined
    normal = any_normal(e1);  // opposite sides: every great circle is shortest, pick one
  }
  normal.normalize();
  // Positive sense about n = (a - c) x (b - c) is the short way (theta in [0, pi]); side -1
  // goes the other way round the same great circle: angle 2 pi - theta, e2 reversed.
  const double sense = side < 0 ? -1.0 : 1.0;
  const Vector3d e2 = sense * normal.cross(e1);
  double theta = std::atan2(pb.dot(e2), pb.dot(e1));  // in [0, pi] for the short way
  if (theta < 0) theta += 2 * std::numbers::pi;
  const double alpha_a = off_tangent(da, r), alpha_b = off_tangent(db, r);
  const double phi = theta - alpha_a - alpha_b;
  if (phi <= 0) return straight_segment(a, b);
  const Vector3d ta = c + r * (std::cos(alpha_a) * e1 + std::sin(alpha_a) * e2);
  const double beta = theta - alpha_b;
  const Vector3d tb = c + r * (std::cos(beta) * e1 + std::sin(beta) * e2);
  const double sa = straight_part(da, r), sb = straight_part(db, r);
  SegmentGeometry g = wrapped(a, b, ta, tb, sa + sb + r * phi, phi);
  // An end on the sphere: the strand leaves it along the great circle.
  on_surface_ends(g, sa, sb, e2, std::sin(beta) * e1 - std::cos(beta) * e2);
  g.sphere_center = c;
  g.sphere_radius = r;
  g.sphere_sense = sense;
  return g;
}

SegmentGeometry cylinder_segment(const Vector3d& a, const Vector3d& b, const Vector3d& c,
                                 const Vector3d& axis, double r, int side, Ends ends) {
  const Vector3d pa = a - c, pb = b - c;
  const double ha = pa.dot(axis), hb = pb.dot(axis);
  const Vector3d qa = pa - ha * axis, qb = pb - hb * axis;  // parts normal to the axis
  const double da = qa.norm(), db = qb.norm();
  if (!wraps_from(da, db, r, ends)) return straight_segment(a, b);
  const Vector3d e1 = qa / da, e2 = axis.cross(e1);
  const double beta = std::atan2(qb.dot(e2), qb.dot(e1));  // (-pi, pi], positive sense
  constexpr double kTwoPi = 2 * std::numbers::pi;
  double sense = side > 0 ? 1.0 : side < 0 ? -1.0 : (beta >= 0 ? 1.0 : -1.0);
  double theta = sense * beta;  // angle travelled from a to b in the chosen sense
  if (theta < 0) theta += kTwoPi;
  const double alpha_a = off_tangent(da, r), alpha_b = off_tangent(db, r);
  const double phi = theta - alpha_a - alpha_b;
  if (phi <= 0) return straight_segment(a, b);  // the straight line passes on that side
  // Unrolled, the straight parts and the helix are one straight line of slope h / L2.
  const double sa = straight_part(da, r), sb = straight_part(db, r);
  const double plane_length = sa + sb + r * phi, h = hb - ha;
  const double length = std::sqrt(plane_length * plane_length + h * h);
  const auto on_circle = [&](double ang) {
    return Vector3d(r * (std::cos(ang) * e1 + sense * std::sin(ang) * e2));
  };
  const Vector3d ta = c + on_circle(alpha_a) + (ha + h * sa / plane_length) * axis;
  const Vector3d tb = c + on_circle(theta - alpha_b) + (hb - h * sb / plane_length) * axis;
  SegmentGeometry g = wrapped(a, b, ta, tb, length, phi);
  // An end on the cylinder: the strand leaves it along the helix (unit: L2 / l around, h / l
  // along the axis).
  const auto along = [&](double ang) {
    return Vector3d(-std::sin(ang) * e1 + sense * std::cos(ang) * e2);
  };
  const double around = plane_length / length, up = h / length;
  on_surface_ends(g, sa, sb, around * along(alpha_a) + up * axis,
                  -(around * along(theta - alpha_b) + up * axis));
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

namespace {

/// dl/da and dl/db (stacked, 6) of the sphere-wrapped length l = s_a + s_b + r (theta -
/// acos(r/d_a) - acos(r/d_b)), s = sqrt(d^2 - r^2): dl/da = (s_a/d_a) u_a - sense (r/d_a) t_a,
/// with u_a the unit of a - c and t_a the unit normal to it in the plane, toward b (the same
/// at b). In T, so that one forward-mode pass gives its Jacobian, the Hessian.
template <class T>
Eigen::Matrix<T, 6, 1> sphere_gradient(const Eigen::Matrix<T, 3, 1>& a,
                                       const Eigen::Matrix<T, 3, 1>& b, const Vector3d& c,
                                       double r, double sense) {
  using std::sqrt;
  const Eigen::Matrix<T, 3, 1> pa = a - c.cast<T>(), pb = b - c.cast<T>();
  const T da = pa.norm(), db = pb.norm();
  const Eigen::Matrix<T, 3, 1> ua = pa / da, ub = pb / db;
  const T cos_theta = ua.dot(ub);
  const T sin_theta = ua.cross(ub).norm();
  const Eigen::Matrix<T, 3, 1> ta = (ub - cos_theta * ua) / sin_theta;
  const Eigen::Matrix<T, 3, 1> tb = (ua - cos_theta * ub) / sin_theta;
  const T sa = sqrt(da * da - r * r), sb = sqrt(db * db - r * r);
  Eigen::Matrix<T, 6, 1> out;
  out.template head<3>() = (sa / da) * ua - (sense * r / da) * ta;
  out.template tail<3>() = (sb / db) * ub - (sense * r / db) * tb;
  return out;
}

}  // namespace

bool sphere_length_hessian(const SegmentGeometry& g, const Vector3d& a, const Vector3d& b,
                           Eigen::Matrix3d& aa, Eigen::Matrix3d& bb, Eigen::Matrix3d& ab) {
  if (!g.wrapped || g.sphere_radius <= 0) return false;
  const Vector3d pa = a - g.sphere_center, pb = b - g.sphere_center;
  if (pa.cross(pb).norm() < 1e-6 * pa.norm() * pb.norm()) return false;  // plane undefined
  using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
  Eigen::Matrix<Dual, 3, 1> xa, xb;
  for (int i = 0; i < 3; ++i) {
    xa[i] = Dual(a[i], 6, i);
    xb[i] = Dual(b[i], 6, 3 + i);
  }
  const Eigen::Matrix<Dual, 6, 1> grad =
      sphere_gradient<Dual>(xa, xb, g.sphere_center, g.sphere_radius, g.sphere_sense);
  Eigen::Matrix<double, 6, 6> h;
  for (int i = 0; i < 6; ++i) h.row(i) = grad[i].derivatives().transpose();
  h = 0.5 * (h + h.transpose());  // symmetric up to rounding
  aa = h.topLeftCorner<3, 3>();
  bb = h.bottomRightCorner<3, 3>();
  ab = h.topRightCorner<3, 3>();
  return aa.allFinite() && bb.allFinite() && ab.allFinite();
}

SegmentGeometry obstacle_segment(const Vector3d& a, const Vector3d& b, const Obstacle& o,
                                 Ends ends) {
  return o.cylinder ? cylinder_segment(a, b, o.center, o.axis, o.radius, o.side, ends)
                    : sphere_segment(a, b, o.center, o.radius, o.side, ends);
}

namespace {

/// Where the path arrives at piece i: the exit of the last touched piece before it, else a.
Vector3d point_before(std::span<const SegmentGeometry> pieces, size_t i, const Vector3d& a) {
  for (size_t j = i; j-- > 0;)
    if (pieces[j].wrapped) return pieces[j].tangent_b;
  return a;
}

/// Where the path goes after piece i: the entry of the next touched piece, else b.
Vector3d point_after(std::span<const SegmentGeometry> pieces, size_t i, const Vector3d& b) {
  for (size_t j = i + 1; j < pieces.size(); ++j)
    if (pieces[j].wrapped) return pieces[j].tangent_a;
  return b;
}

/// One Gauss-Seidel sweep: each piece re-wrapped between its current neighbours. Returns the
/// largest move of a tangent point (mm; infinite when a piece switched on or off).
double sweep(const Vector3d& a, const Vector3d& b, std::span<const Obstacle> obstacles,
             std::span<SegmentGeometry> pieces) {
  double change = 0;
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const Vector3d from = point_before(pieces, i, a), to = point_after(pieces, i, b);
    const SegmentGeometry g = obstacle_segment(from, to, obstacles[i], {from == a, to == b});
    if (g.wrapped != pieces[i].wrapped)
      change = std::numeric_limits<double>::infinity();
    else if (g.wrapped)
      change = std::max({change, (g.tangent_a - pieces[i].tangent_a).norm(),
                         (g.tangent_b - pieces[i].tangent_b).norm()});
    pieces[i] = g;
  }
  return change;
}

}  // namespace

// Gauss-Seidel on the tangent points: at its fixed point every straight part is tangent to
// the surfaces at both its ends and every arc is a geodesic, which is the shortest path
// through the sequence (each piece is the shortest path between its neighbours). Sweeps are
// bounded; the length is stationary in the tangent points, so a last small move changes it
// only to second order.
SegmentGeometry wrap_sequence(const Vector3d& a, const Vector3d& b,
                              std::span<const Obstacle> obstacles,
                              std::span<SegmentGeometry> pieces) {
  if (obstacles.size() == 1) return pieces[0] = obstacle_segment(a, b, obstacles[0]);
  for (SegmentGeometry& p : pieces) p = SegmentGeometry{};  // untouched to start with
  constexpr int kMaxSweeps = 1000;
  const double tol = 1e-12 * std::max(1.0, 1e-3 * (a.norm() + b.norm()));  // mm
  for (int k = 0; k < kMaxSweeps; ++k)
    if (sweep(a, b, obstacles, pieces) <= tol) break;
  SegmentGeometry out;
  Vector3d last = a;
  double length = 0;
  for (size_t i = 0; i < pieces.size(); ++i) {
    SegmentGeometry& p = pieces[i];
    if (!p.wrapped) continue;
    const double arc = std::max(0.0, p.length - p.straight_a - p.straight_b);
    if (!out.wrapped) out.tangent_a = p.tangent_a;
    out.wrapped = true;
    out.angle += p.angle;
    out.tangent_b = p.tangent_b;
    length += (p.tangent_a - last).norm() + arc;
    p.dir_a = unit_or_zero(p.tangent_a - last);
    p.dir_b = unit_or_zero(p.tangent_b - point_after(pieces, i, b));
    last = p.tangent_b;
  }
  if (!out.wrapped) return straight_segment(a, b);
  const auto touched = std::count_if(pieces.begin(), pieces.end(),
                                     [](const SegmentGeometry& p) { return p.wrapped; });
  if (touched == 1) {  // that piece is the whole path a -> b: its exact-Hessian data holds
    const SegmentGeometry& p =
        *std::find_if(pieces.begin(), pieces.end(), [](const SegmentGeometry& q) { return q.wrapped; });
    out.axis = p.axis;
    out.plane_length = p.plane_length;
    out.plane_a = p.plane_a;
    out.plane_b = p.plane_b;
    out.sphere_center = p.sphere_center;
    out.sphere_radius = p.sphere_radius;
    out.sphere_sense = p.sphere_sense;
  }
  out.length = length + (b - last).norm();
  out.straight_a = (out.tangent_a - a).norm();
  out.straight_b = (out.tangent_b - b).norm();
  out.dir_a = unit_or_zero(out.tangent_a - a);
  out.dir_b = unit_or_zero(out.tangent_b - b);
  return out;
}

}  // namespace sinew::geometry
