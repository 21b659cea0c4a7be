// Wrapped segment lengths against an independent shortest path (a polyline relaxed outside
// the obstacle) for many end-point placements, wrapping or not, and closed forms.
#include "runtime/wrap.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using Eigen::Vector3d;
using namespace sinew::runtime;

namespace {

/// Pushes p out of the obstacle: a sphere (axis zero) or an infinite cylinder along `axis`.
Vector3d push_out(const Vector3d& p, const Vector3d& c, const Vector3d& axis, double r) {
  Vector3d d = p - c;
  if (axis.norm() > 0) d -= d.dot(axis) * axis;
  const double n = d.norm();
  return n >= r || n == 0 ? p : Vector3d(p + (r / n - 1) * d);
}

/// Length of the shortest path a -> b outside the obstacle, by Gauss-Seidel smoothing of a
/// polyline with projection, refined from 8 to 256 segments.
double polyline_shortest(const Vector3d& a, const Vector3d& b, const Vector3d& c,
                         const Vector3d& axis, double r) {
  std::vector<Vector3d> pts;
  for (int i = 0; i <= 8; ++i) pts.push_back(push_out(a + (b - a) * (i / 8.0), c, axis, r));
  for (int level = 0; level < 6; ++level) {
    for (int it = 0; it < (level == 0 ? 400 : 150); ++it)
      for (size_t i = 1; i + 1 < pts.size(); ++i)
        pts[i] = push_out(0.5 * (pts[i - 1] + pts[i + 1]), c, axis, r);
    if (level == 5) break;
    std::vector<Vector3d> finer;
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
      finer.push_back(pts[i]);
      finer.push_back(push_out(0.5 * (pts[i] + pts[i + 1]), c, axis, r));
    }
    finer.push_back(pts.back());
    pts = std::move(finer);
  }
  double l = 0;
  for (size_t i = 0; i + 1 < pts.size(); ++i) l += (pts[i + 1] - pts[i]).norm();
  return l;
}

Vector3d random_outside(std::mt19937& rng, const Vector3d& axis, double r) {
  std::uniform_real_distribution<double> u(-1, 1);
  for (;;) {
    Vector3d p(u(rng), u(rng), u(rng));
    p *= 4 * r;
    Vector3d radial = p;
    if (axis.norm() > 0) radial -= radial.dot(axis) * axis;
    if (radial.norm() > 1.2 * r) return p;
  }
}

bool outside(Vector3d p, const Vector3d& axis, double r) {
  if (axis.norm() > 0) p -= p.dot(axis) * axis;
  return p.norm() > 1.2 * r;
}

}  // namespace

TEST_CASE("cylinder wrap lengths match the relaxed shortest path", "[runtime][wrap]") {
  std::mt19937 rng(7);
  const Vector3d c(0.5, -0.3, 0.2), axis = Vector3d(0.2, 0.1, 1).normalized();
  const double r = 5;
  int wrapped = 0, straight = 0;
  for (int k = 0; k < 20; ++k) {
    const Vector3d a = c + random_outside(rng, axis, r);
    Vector3d b = c + random_outside(rng, axis, r);
    if (k % 2 == 0) b = c - 0.8 * (b - c).norm() / (a - c).norm() * (a - c) + 0.3 * (b - c);
    if (!outside(b - c, axis, r)) continue;
    const SegmentGeometry g = cylinder_segment(a, b, c, axis, r, 0);
    const double reference = polyline_shortest(a, b, c, axis, r);
    CAPTURE(k, g.wrapped, g.angle);
    CHECK(g.length == Approx(reference).epsilon(2e-4));
    CHECK(g.length >= (b - a).norm() - 1e-12);
    (g.wrapped ? wrapped : straight)++;
    if (!g.wrapped) CHECK(g.length == Approx((b - a).norm()));
  }
  CHECK(wrapped >= 4);
  CHECK(straight >= 3);
}

TEST_CASE("sphere wrap lengths match the relaxed shortest path", "[runtime][wrap]") {
  std::mt19937 rng(11);
  const Vector3d c(1, 2, -1), no_axis = Vector3d::Zero();
  const double r = 4;
  int wrapped = 0, straight = 0;
  for (int k = 0; k < 20; ++k) {
    const Vector3d a = c + random_outside(rng, no_axis, r);
    Vector3d b = c + random_outside(rng, no_axis, r);
    if (k % 2 == 0) b = c - 0.8 * (b - c).norm() / (a - c).norm() * (a - c) + 0.3 * (b - c);
    if (!outside(b - c, no_axis, r)) continue;
    const SegmentGeometry g = sphere_segment(a, b, c, r);
    CAPTURE(k, g.wrapped, g.angle);
    CHECK(g.length == Approx(polyline_shortest(a, b, c, no_axis, r)).epsilon(2e-4));
    (g.wrapped ? wrapped : straight)++;
  }
  CHECK(wrapped >= 4);
  CHECK(straight >= 3);
}

TEST_CASE("forced side: over the top of a cylinder, half a turn", "[runtime][wrap]") {
  const Vector3d c(0, 0, 0), z(0, 0, 1);
  const Vector3d a(-5, -30, 0), b(5, -30, 7);
  // Shortest: the straight line below the cylinder, no contact.
  const SegmentGeometry shortest = cylinder_segment(a, b, c, z, 5, 0);
  CHECK_FALSE(shortest.wrapped);
  // The negative sense goes over the top: 30 mm up, a half turn of radius 5, 30 mm down,
  // unrolled into one straight line with the 7 mm rise.
  const SegmentGeometry over = cylinder_segment(a, b, c, z, 5, -1);
  REQUIRE(over.wrapped);
  CHECK(over.angle == Approx(std::numbers::pi));
  CHECK(over.length == Approx(std::hypot(60 + 5 * std::numbers::pi, 7.0)));
  CHECK(over.tangent_a.x() == Approx(-5));
  CHECK(over.tangent_a.y() == Approx(0).margin(1e-12));
  // The positive sense from a to b is the short way below: the straight line again.
  CHECK_FALSE(cylinder_segment(a, b, c, z, 5, +1).wrapped);
}

TEST_CASE("wrapped length gradient is minus the end directions", "[runtime][wrap]") {
  const Vector3d c(0, 2, 0), z(0, 0, 1);
  const Vector3d a(-20, 0, 1), b(20, -1, -2);
  for (int surface = 0; surface < 2; ++surface) {
    const auto length = [&](const Vector3d& pa, const Vector3d& pb) {
      return surface == 0 ? cylinder_segment(pa, pb, c, z, 5, 0) : sphere_segment(pa, pb, c, 5);
    };
    const SegmentGeometry g = length(a, b);
    REQUIRE(g.wrapped);
    for (int i = 0; i < 3; ++i) {
      const Vector3d h = 1e-6 * Vector3d::Unit(i);
      const double da = (length(a + h, b).length - length(a - h, b).length) / 2e-6;
      const double db = (length(a, b + h).length - length(a, b - h).length) / 2e-6;
      CHECK(da == Approx(-g.dir_a[i]).margin(1e-6));
      CHECK(db == Approx(-g.dir_b[i]).margin(1e-6));
    }
  }
}

TEST_CASE("cylinder wrap length Hessian matches finite differences of the gradient",
          "[runtime][wrap]") {
  const Vector3d c(0, 2, 0), u = Vector3d(0.2, 0.1, 1).normalized();
  const Vector3d a(-20, 0, 1), b(20, -1, -6);  // a helix: the ends differ along the axis
  const SegmentGeometry g = cylinder_segment(a, b, c, u, 5, 0);
  REQUIRE(g.wrapped);
  Eigen::Matrix3d aa, bb, ab;
  REQUIRE(cylinder_length_hessian(g, aa, bb, ab));
  for (int i = 0; i < 3; ++i) {
    const Vector3d h = 1e-5 * Vector3d::Unit(i);
    // d(-dir_a)/da_i, d(-dir_b)/db_i and d(-dir_a)/db_i by central differences.
    const Vector3d daa = -(cylinder_segment(a + h, b, c, u, 5, 0).dir_a -
                           cylinder_segment(a - h, b, c, u, 5, 0).dir_a) /
                         2e-5;
    const Vector3d dbb = -(cylinder_segment(a, b + h, c, u, 5, 0).dir_b -
                           cylinder_segment(a, b - h, c, u, 5, 0).dir_b) /
                         2e-5;
    const Vector3d dab = -(cylinder_segment(a, b + h, c, u, 5, 0).dir_a -
                           cylinder_segment(a, b - h, c, u, 5, 0).dir_a) /
                         2e-5;
    for (int k = 0; k < 3; ++k) {
      CHECK(aa(k, i) == Approx(daa[k]).margin(1e-6));
      CHECK(bb(k, i) == Approx(dbb[k]).margin(1e-6));
      CHECK(ab(k, i) == Approx(dab[k]).margin(1e-6));
    }
  }
}

// An end placed on the surface (an origin on a bone, written at exactly r) is its own tangent
// point: the wrap holds, continuous with the end just outside, and the end's direction is the
// path's (once: the straight segment through the bone, as if inside). Within the surface
// tolerance inside, the same; deeper, straight.
TEST_CASE("an end on the surface starts its wrap there", "[runtime][wrap]") {
  const Vector3d c(0, 0, 0), z(0, 0, 1), b(20, -10, 3);
  for (int surface = 0; surface < 2; ++surface) {
    CAPTURE(surface);
    const auto over = [&](const Vector3d& pa, const Vector3d& pb) {
      return surface == 0 ? cylinder_segment(pa, pb, c, z, 10, 0) : sphere_segment(pa, pb, c, 10);
    };
    for (double y : {10.0, 10 - 1e-7, 10 + 1e-9}) {
      CAPTURE(y);
      const Vector3d a(0, y, 0);
      const SegmentGeometry on = over(a, b), near = over(Vector3d(0, 10 + 1e-7, 0), b);
      REQUIRE(on.wrapped);
      // The length is continuous to first order; the angle and the tangent point as
      // sqrt(depth): acos(r / (r + 1e-7)) = 1.4e-4 rad.
      CHECK(on.length == Approx(near.length).margin(1e-6));
      CHECK(on.angle == Approx(near.angle).margin(2e-4));
      CHECK((on.tangent_a - Vector3d(0, 10, 0)).norm() < 2e-3);
      CHECK(on.straight_a == Approx(0).margin(1e-3));
      // The end is pulled along the surface (+x at the top), not into it, and the gradient
      // of the length is still minus its direction (one-sided: outward the length is not
      // differentiable at the surface, tangentially it is).
      CHECK(on.dir_a.norm() == Approx(1));
      CHECK((on.dir_a - near.dir_a).norm() < 1e-3);
      CHECK(std::abs(on.dir_a.y()) < 1e-3);
      const Vector3d hx = 1e-6 * Vector3d::UnitX();
      const double dx = (over(a + hx, b).length - over(a - hx, b).length) / 2e-6;
      CHECK(dx == Approx(-on.dir_a.x()).margin(1e-4));
    }
    CHECK_FALSE(over(Vector3d(0, 10 - 1e-3, 0), b).wrapped);  // inside: straight
    // Both ends on the surface: the arc alone, r * angle.
    const SegmentGeometry arc = over(Vector3d(0, 10, 0), Vector3d(10, 0, 0));
    REQUIRE(arc.wrapped);
    CHECK(arc.length == Approx(10 * std::numbers::pi / 2).epsilon(1e-12));
    CHECK((arc.dir_a - Vector3d(1, 0, 0)).norm() < 1e-12);
    CHECK((arc.dir_b - Vector3d(0, 1, 0)).norm() < 1e-12);
  }
}

TEST_CASE("ends inside the obstacle give the straight segment", "[runtime][wrap]") {
  const Vector3d c(0, 0, 0);
  const SegmentGeometry g = sphere_segment(Vector3d(1, 0, 0), Vector3d(20, 0, 0), c, 5);
  CHECK_FALSE(g.wrapped);
  CHECK(g.length == Approx(19));
  CHECK(std::isfinite(
      cylinder_segment(Vector3d(0, 0, 0), Vector3d(0, 0, 9), c, Vector3d(0, 0, 1), 5, 0).length));
}

TEST_CASE("sphere side: -1 goes the long way under, 0 and +1 the short way", "[runtime][wrap]") {
  // S = SPHERE (0,0,0) 50 mm, ends at (-+100, 0, 70) mm: the straight line passes 20 mm above.
  const Vector3d c(0, 0, 0), a(-100, 0, 70), b(100, 0, 70);
  const double r = 50;
  for (int side : {0, 1}) {
    const SegmentGeometry g = sphere_segment(a, b, c, r, side);
    CHECK_FALSE(g.wrapped);
    CHECK(g.length == Approx(200));
  }
  // Independently: two tangents sqrt(d^2 - r^2) and the great-circle arc the long way,
  // 2 pi minus the angle between the ends minus each tangent's angle acos(r / d).
  const double d = std::hypot(100.0, 70.0);
  const double between = 2 * std::atan2(100.0, 70.0);  // a and b are 0.96 rad off +z
  const double arc = 2 * std::numbers::pi - between - 2 * std::acos(r / d);
  const double expected = 2 * std::sqrt(d * d - r * r) + r * arc;
  CHECK(expected == Approx(325.99).margin(0.005));
  const SegmentGeometry g = sphere_segment(a, b, c, r, -1);
  REQUIRE(g.wrapped);
  CHECK(g.length == Approx(expected).epsilon(1e-12));
  CHECK(g.angle == Approx(arc).epsilon(1e-12));
  // Tangent points on the sphere, below its centre, each straight part tangent there.
  for (const Vector3d& t : {g.tangent_a, g.tangent_b}) {
    CHECK((t - c).norm() == Approx(r).epsilon(1e-12));
    CHECK(t.z() < 0);
    CHECK(t.y() == Approx(0).margin(1e-12));
  }
  CHECK((g.tangent_a - a).dot(g.tangent_a - c) == Approx(0).margin(1e-9));
  CHECK((g.tangent_b - b).dot(g.tangent_b - c) == Approx(0).margin(1e-9));
  // The length's gradient is still minus the end directions.
  const Vector3d a2(-100, 10, 60);
  for (int i = 0; i < 3; ++i) {
    const Vector3d h = 1e-6 * Vector3d::Unit(i);
    const double da =
        (sphere_segment(a2 + h, b, c, r, -1).length - sphere_segment(a2 - h, b, c, r, -1).length) /
        2e-6;
    CHECK(da == Approx(-sphere_segment(a2, b, c, r, -1).dir_a[i]).margin(1e-6));
  }
}

namespace {

Obstacle cylinder_z(double x, double r, int side) {
  Obstacle o;
  o.cylinder = true;
  o.center = Vector3d(x, 0, 0);
  o.axis = Vector3d::UnitZ();
  o.radius = r;
  o.side = side;
  return o;
}

}  // namespace

TEST_CASE("two cylinders in sequence: tangent lines, arcs, a force on each", "[runtime][wrap]") {
  // Y1, Y2: R 20 mm at x = -+30 mm (axis z); ends at x = -+100 mm; side +1 about z from a to b
  // passes below both. Closed form: tangents sqrt(70^2 - 20^2) from each end, the common
  // tangent y = -20 between (-30, -20) and (30, -20), arcs of asin(20 / 70) each.
  const Vector3d a(-100, 0, 0), b(100, 0, 0);
  const std::vector<Obstacle> obstacles = {cylinder_z(-30, 20, 1), cylinder_z(30, 20, 1)};
  std::vector<SegmentGeometry> pieces(2);
  const SegmentGeometry g = wrap_sequence(a, b, obstacles, pieces);
  const double tangent = std::sqrt(70.0 * 70 - 20 * 20), arc = std::asin(20.0 / 70);
  REQUIRE(g.wrapped);
  REQUIRE(pieces[0].wrapped);
  REQUIRE(pieces[1].wrapped);
  CHECK(g.length == Approx(2 * tangent + 2 * 20 * arc + 60).epsilon(1e-12));
  CHECK(pieces[0].angle == Approx(arc).epsilon(1e-10));
  CHECK(pieces[1].angle == Approx(arc).epsilon(1e-10));
  CHECK(pieces[0].tangent_b.x() == Approx(-30).margin(1e-9));
  CHECK(pieces[0].tangent_b.y() == Approx(-20).margin(1e-9));
  CHECK(pieces[1].tangent_a.x() == Approx(30).margin(1e-9));
  // Each surface's force on the strand, T (u_in - u_out) per unit tension: at Y1 the path
  // turns from its first tangent (angle -arc below +x) onto +x.
  const Vector3d u_in(std::cos(arc), -std::sin(arc), 0), along(1, 0, 0);
  const Vector3d f1 = pieces[0].dir_a + pieces[0].dir_b, f2 = pieces[1].dir_a + pieces[1].dir_b;
  CHECK((f1 - (u_in - along)).norm() < 1e-10);
  const Vector3d u_out(std::cos(arc), std::sin(arc), 0);
  CHECK((f2 - (along - u_out)).norm() < 1e-10);
  CHECK(f1.norm() == Approx(2 * std::sin(arc / 2)).epsilon(1e-10));
  // The strand balances: the surfaces' pushes equal the ends' pulls on it (dir_a + dir_b).
  CHECK((f1 + f2 - (g.dir_a + g.dir_b)).norm() < 1e-12);
  // End directions are the length's gradient, tangent points free to move.
  for (int i = 0; i < 3; ++i) {
    const Vector3d h = 1e-6 * Vector3d::Unit(i);
    std::vector<SegmentGeometry> scratch(2);
    const double lp = wrap_sequence(a + h, b, obstacles, scratch).length;
    const double lm = wrap_sequence(a - h, b, obstacles, scratch).length;
    CHECK((lp - lm) / 2e-6 == Approx(-g.dir_a[i]).margin(1e-6));
  }
}

TEST_CASE("a surface in a sequence switches off where the path misses it", "[runtime][wrap]") {
  // Y2 far above the path: the sequence is the single wrap over Y1, Y2 untouched.
  const Vector3d a(-100, 0, 0), b(100, -10, 3);
  Obstacle far = cylinder_z(30, 20, 1);
  far.center = Vector3d(30, 200, 0);
  const std::vector<Obstacle> obstacles = {cylinder_z(-30, 20, 1), far};
  std::vector<SegmentGeometry> pieces(2);
  const SegmentGeometry g = wrap_sequence(a, b, obstacles, pieces);
  const SegmentGeometry single = obstacle_segment(a, b, obstacles[0]);
  REQUIRE(single.wrapped);
  CHECK(pieces[0].wrapped);
  CHECK_FALSE(pieces[1].wrapped);
  CHECK(g.length == Approx(single.length).epsilon(1e-14));
  // Both missed: the straight line.
  Obstacle far1 = far;
  far1.center = Vector3d(-30, 200, 0);
  const std::vector<Obstacle> none = {far1, far};
  const SegmentGeometry s = wrap_sequence(a, b, none, pieces);
  CHECK_FALSE(s.wrapped);
  CHECK(s.length == Approx((b - a).norm()));
}

TEST_CASE("two spheres in sequence match the relaxed shortest path", "[runtime][wrap]") {
  // Independent: a polyline from a to b smoothed with both spheres pushing it out (as
  // polyline_shortest does for one), against wrap_sequence's tangent-point fixed point.
  const Vector3d c1(-15, 0, 0), c2(15, 1, 0), none(0, 0, 0);
  const double r = 5;
  const auto shortest = [&](const Vector3d& a, const Vector3d& b) {
    const auto out = [&](const Vector3d& p) {
      return push_out(push_out(p, c1, none, r), c2, none, r);
    };
    std::vector<Vector3d> pts;
    for (int i = 0; i <= 64; ++i) pts.push_back(out(a + (b - a) * (i / 64.0)));
    for (int level = 0; level < 4; ++level) {
      for (int it = 0; it < 3000; ++it)
        for (size_t i = 1; i + 1 < pts.size(); ++i) pts[i] = out(0.5 * (pts[i - 1] + pts[i + 1]));
      if (level == 3) break;
      std::vector<Vector3d> finer;
      for (size_t i = 0; i + 1 < pts.size(); ++i) {
        finer.push_back(pts[i]);
        finer.push_back(out(0.5 * (pts[i] + pts[i + 1])));
      }
      finer.push_back(pts.back());
      pts = std::move(finer);
    }
    double l = 0;
    for (size_t i = 0; i + 1 < pts.size(); ++i) l += (pts[i + 1] - pts[i]).norm();
    return l;
  };
  Obstacle s1, s2;
  s1.center = c1;
  s2.center = c2;
  s1.radius = s2.radius = r;
  const std::vector<Obstacle> obstacles = {s1, s2};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-4, 4);
  int both = 0;
  for (int k = 0; k < 6; ++k) {
    const Vector3d a(-40, u(rng), u(rng)), b(40, u(rng), u(rng));
    std::vector<SegmentGeometry> pieces(2);
    const SegmentGeometry g = wrap_sequence(a, b, obstacles, pieces);
    CAPTURE(k, pieces[0].wrapped, pieces[1].wrapped);
    CHECK(g.length == Approx(shortest(a, b)).epsilon(2e-5));
    if (pieces[0].wrapped && pieces[1].wrapped) ++both;
  }
  CHECK(both >= 3);
}

TEST_CASE("sphere wrap length Hessian matches finite differences of the gradient",
          "[runtime][wrap]") {
  const Vector3d c(1, 2, -1);
  // Short way, long way, and ends at different heights (the great circle's plane tilted).
  for (int side : {0, -1}) {
    const Vector3d a(-20, 3, 4), b(18, -2, -7);
    const SegmentGeometry g = sphere_segment(a, b, c, 6, side);
    REQUIRE(g.wrapped);
    Eigen::Matrix3d aa, bb, ab;
    REQUIRE(sphere_length_hessian(g, a, b, aa, bb, ab));
    for (int i = 0; i < 3; ++i) {
      const Vector3d h = 1e-5 * Vector3d::Unit(i);
      const Vector3d daa =
          -(sphere_segment(a + h, b, c, 6, side).dir_a - sphere_segment(a - h, b, c, 6, side).dir_a) /
          2e-5;
      const Vector3d dbb =
          -(sphere_segment(a, b + h, c, 6, side).dir_b - sphere_segment(a, b - h, c, 6, side).dir_b) /
          2e-5;
      const Vector3d dab =
          -(sphere_segment(a, b + h, c, 6, side).dir_a - sphere_segment(a, b - h, c, 6, side).dir_a) /
          2e-5;
      for (int k = 0; k < 3; ++k) {
        INFO("side " << side << ", entry " << k << "," << i);
        CHECK(aa(k, i) == Approx(daa[k]).margin(1e-7));
        CHECK(bb(k, i) == Approx(dbb[k]).margin(1e-7));
        CHECK(ab(k, i) == Approx(dab[k]).margin(1e-7));
      }
    }
  }
  // Not for a straight segment, nor where a, b and the centre are collinear.
  Eigen::Matrix3d aa, bb, ab;
  CHECK_FALSE(sphere_length_hessian(straight_segment(Vector3d(0, 9, 0), Vector3d(5, 9, 0)),
                                    Vector3d(0, 9, 0), Vector3d(5, 9, 0), aa, bb, ab));
}
