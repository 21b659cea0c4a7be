// S7013 (runtime/surface_check.cpp, changed_sides): a short-way wrap whose solve carried the
// strand through its surface to the other side is told; a strand that stays on its side (or
// lifts off on the side it wrapped) is not.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "build.hpp"

using namespace sinew;
using runtime::SolverKind;
using runtime::SurfaceFinding;
using test::Builder;

namespace {

/// A rope from grounded A over a sphere of radius 20 mm at the origin to a free node C loaded
/// with 200 N down (the hostile review's drape). C starts at (cx, cy).
Builder drape(double ax, double ay, double cx, double cy, double rest) {
  Builder b;
  auto a = b.ground("A", {ax, ay, 0});
  auto c = b.node("C", {cx, cy, 0});
  auto p = b.surface(ir::SurfaceKind::sphere, {0, 0, 0}, 20);
  auto rope = b.tendon("ROPE", {a, c}, 785.398, rest);
  b.m.elements[rope.index()].wraps.push_back({0, p, 0});
  b.load(c, {0, -200, 0});
  return b;
}

size_t changed_sides(const runtime::CaseResult& r) {
  size_t n = 0;
  for (const SurfaceFinding& f : r.surface_findings)
    n += f.kind == SurfaceFinding::Kind::changed_side;
  return n;
}

}  // namespace

TEST_CASE("a drape carried through its sphere is told (S7013)", "[runtime][wrap][side]") {
  // The review's model: the rope starts over the upper right of the ball and C ends below A,
  // the rope straight past the ball's left: it crossed the centre.
  Builder b =
      drape(-27.062087125311525, 77.39233507279809, 20, -37.68136707679974, 131.0832770778112);
  for (const SolverKind solver : {SolverKind::newton, SolverKind::relax}) {
    CAPTURE(static_cast<int>(solver));
    const auto res = test::solve(b.m, solver);
    REQUIRE(res.report.converged());
    REQUIRE(res.nodes[1].position[0] < 0);  // C ended left of the ball (both solvers)
    CHECK(changed_sides(res) == 1);
    for (const SurfaceFinding& f : res.surface_findings)
      if (f.kind == SurfaceFinding::Kind::changed_side) {
        CHECK(f.turn_deg > 90);
        CHECK(!f.still_wrapped);
      }
  }
}

TEST_CASE("a drape that stays on its side is not told", "[runtime][wrap][side]") {
  // A straight above the ball, C started right of it and below the centre: the rope stays
  // draped (C hangs at x = +20, tangent) and no S7013.
  Builder b = drape(0, 60, 30, -10, 60);
  const auto res = test::solve(b.m, SolverKind::newton);
  REQUIRE(res.report.converged());
  CHECK(res.nodes[1].position[0] == Approx(20).margin(1e-6));
  CHECK(std::hypot(res.surfaces[0].reaction[0], res.surfaces[0].reaction[1]) > 1);
  CHECK(changed_sides(res) == 0);
}

TEST_CASE("random drapes: S7013 exactly when the centre changes sides of the rope",
          "[runtime][wrap][side]") {
  // The family the review drew: A above-left, C right of the ball, rest lengths 0.9-1.5 of
  // the start path. In the plane, the rope went through the ball exactly when the centre
  // changed sides of the chord A -> C: the sign of (C - A) x (O - A) at the start and at the
  // end (an independent test of the 3-D arc-side rule).
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> ax(-40, -21), ay(40, 90), cy(-40, 10), f(0.9, 1.5);
  int told = 0, crossed = 0;
  for (int i = 0; i < 40; ++i) {
    const double a_x = ax(rng), a_y = ay(rng), c_y = cy(rng);
    const double start = std::hypot(20 - a_x, c_y - a_y);
    Builder b = drape(a_x, a_y, 20, c_y, f(rng) * start);
    const auto res = test::solve(b.m, SolverKind::newton);
    if (!res.report.converged()) continue;
    const auto& c = res.nodes[1].position;
    const double before = (20 - a_x) * (0 - a_y) - (c_y - a_y) * (0 - a_x);
    const double after = (c[0] - a_x) * (0 - a_y) - (c[1] - a_y) * (0 - a_x);
    const bool far = (before > 0) != (after > 0);
    CAPTURE(i, a_x, a_y, c_y, c[0], c[1]);
    CHECK(changed_sides(res) == (far ? 1u : 0u));
    told += static_cast<int>(changed_sides(res));
    crossed += far;
  }
  CHECK(told == crossed);
  CHECK(crossed > 0);  // the family does cross: the check is exercised
}
