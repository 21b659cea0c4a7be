// Closed-form statics (issue 2, PHYSICS.md checks 1 and 3): both solvers against the answers.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "build.hpp"

using namespace sinew;
using runtime::SolverKind;
using test::Builder;

namespace {

/// Sag z (mm, > 0) of the middle node of a V-cable: two strands of EA, rest length L0 from
/// grounded points at +-d, a downward pull W; solves 2 T z / l = W by bisection.
double v_cable_sag(double d, double l0, double ea, double w) {
  double lo = 0, hi = 10 * l0;
  for (int i = 0; i < 200; ++i) {
    const double z = 0.5 * (lo + hi), l = std::hypot(d, z);
    const double t = std::max(0.0, ea * (l - l0) / l0);
    (2 * t * z / l < w ? lo : hi) = z;
  }
  return 0.5 * (lo + hi);
}

/// V-cable pulled down by a force-source muscle of force W to a grounded point below.
Builder v_cable(double w, double half_span, double rest, double start_sag) {
  Builder b;
  auto a = b.ground("A", {-half_span, 0, 0});
  auto c = b.ground("B", {half_span, 0, 0});
  auto m = b.node("M", {0, 0, -start_sag});
  auto g = b.ground("G", {0, 0, -200});
  b.tendon("left", {a, m}, 785, rest);
  b.tendon("right", {m, c}, 785, rest);
  b.force_muscle("pull", m, g, w);
  b.the_case();
  return b;
}

}  // namespace

TEST_CASE("V-cable: each half carries W / (2 sin theta)", "[runtime][closed-form]") {
  // Steep V (about 60 degrees): relax's node threshold bounds the tension error by itself.
  const double w = 20;
  const double z = v_cable_sag(20, 40, 785, w);
  const double t_exact = 785 * (std::hypot(20, z) - 40) / 40;
  for (auto kind : {SolverKind::newton, SolverKind::relax}) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(v_cable(w, 20, 40, 20).m, kind);
    REQUIRE(r.report.converged());
    const auto& m = r.nodes[2].position;
    const double theta = std::atan2(-m[2], 20.0);
    const double tol = kind == SolverKind::newton ? 1e-6 : 0.25;
    CHECK(r.elements[0].tension == Approx(w / (2 * std::sin(theta))).margin(tol));
    CHECK(r.elements[0].tension == Approx(t_exact).margin(tol));
    CHECK(r.elements[1].tension == Approx(t_exact).margin(tol));
    CHECK(-m[2] == Approx(z).margin(kind == SolverKind::newton ? 1e-9 : 0.05));
    CHECK(r.elements[2].tension == Approx(w));
    // Grounded A: the strand pulls it down and in; the ground holds it with W / 2 upward.
    REQUIRE(r.nodes[0].reaction);
    CHECK((*r.nodes[0].reaction)[2] == Approx(w / 2).margin(tol));
    if (kind == SolverKind::newton)
      CHECK(r.report.residual < 1e-9);
    else
      CHECK(r.report.residual < 0.25);
  }
}

TEST_CASE("shallow V-cable: relax within threshold / (2 sin theta)", "[runtime][closed-form]") {
  const double w = 20;
  const double z = v_cable_sag(40, 40.5, 785, w);
  const double theta = std::atan2(z, 40.0);
  const double t_exact = 785 * (std::hypot(40, z) - 40.5) / 40.5;
  const auto r = test::solve(v_cable(w, 40, 40.5, 5).m, SolverKind::relax);
  REQUIRE(r.report.converged());
  // The residual bounds the imbalance at M; through statics it bounds each tension's error.
  const double bound = 0.25 * (1 / (2 * std::sin(theta)) + 1 / (2 * std::cos(theta)));
  CHECK(r.elements[0].tension == Approx(t_exact).margin(bound));
  CHECK(r.elements[1].tension == Approx(t_exact).margin(bound));
}

TEST_CASE("V-cable that starts straight and unstressed converges", "[runtime][closed-form]") {
  Builder b;
  auto a = b.ground("A", {-40, 0, 0});
  auto c = b.ground("B", {40, 0, 0});
  auto m = b.node("M", {0, 0, 0});
  b.tendon("left", {a, m});  // rest length = start length: no tension, no lateral stiffness
  b.tendon("right", {m, c});
  b.load(m, {0, 0, -10});
  const double z = v_cable_sag(40, 40, 785, 10);
  for (auto kind : {SolverKind::newton, SolverKind::relax}) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(b.m, kind);
    REQUIRE(r.report.converged());
    CHECK(-r.nodes[2].position[2] == Approx(z).epsilon(kind == SolverKind::newton ? 1e-9 : 0.05));
    const double theta = std::atan2(z, 40.0);
    const double bound = 0.25 * (1 / (2 * std::sin(theta)) + 1 / (2 * std::cos(theta)));
    CHECK(r.elements[0].tension ==
          Approx(10 / (2 * std::sin(theta))).margin(kind == SolverKind::newton ? 1e-6 : bound));
  }
}

TEST_CASE("V-cable pulled by a length actuator (legacy muscle)", "[runtime][closed-form]") {
  Builder b;
  auto a = b.ground("A", {-40, 0, 0});
  auto c = b.ground("B", {40, 0, 0});
  auto m = b.node("M", {0, 0, -5});
  auto g = b.ground("G", {0, 0, -60});
  b.tendon("left", {a, m}, 785, 40.5);
  b.tendon("right", {m, c}, 785, 40.5);
  // A muscle from M to G whose rest length is shorter than the gap: it contracts and pulls.
  auto mu =
      b.element("muscle", {m, g}, ir::LawKind::length_actuator, 200, 40, ir::ElementKind::muscle);
  b.setting(mu).rest_length = 45.0;
  for (auto kind : {SolverKind::newton, SolverKind::relax}) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(b.m, kind);
    REQUIRE(r.report.converged());
    CHECK(r.elements[2].rest_length == 45.0);
    const auto& x = r.nodes[2].position;
    const double theta = std::atan2(-x[2], 40.0);
    const double w = r.elements[2].tension;
    CHECK(w == Approx(200 * (x[2] + 60 - 45) / 45).margin(1e-6));
    CHECK(w > 1);
    const double bound = 0.25 * (1 / (2 * std::sin(theta)) + 1 / (2 * std::cos(theta)));
    CHECK(r.elements[0].tension ==
          Approx(w / (2 * std::sin(theta))).margin(kind == SolverKind::newton ? 1e-6 : bound));
  }
}

TEST_CASE("a tendon that must stay slack carries 0 N", "[runtime][closed-form]") {
  Builder b;
  auto a = b.ground("A", {-40, 0, 0});
  auto c = b.ground("B", {40, 0, 0});
  auto m = b.node("M", {0, 0, -5});
  b.tendon("left", {a, m}, 785, 40.5);
  b.tendon("right", {m, c}, 785, 40.5);
  // Above M, to a point it moves away from... no: M moves down, this one hangs loose.
  auto top = b.ground("T", {0, 0, 10});
  b.tendon("loose", {m, top}, 785, 30);  // rest 30 mm > 15 mm gap: slack whatever happens
  b.load(m, {0, 0, -10});
  for (auto kind : {SolverKind::newton, SolverKind::relax}) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(b.m, kind);
    REQUIRE(r.report.converged());
    CHECK(r.elements[2].tension == 0.0);
    CHECK(r.elements[2].slack);
    CHECK_FALSE(r.elements[0].slack);
  }
}

TEST_CASE("three strands, one goes slack: the other two carry the load", "[runtime][closed-form]") {
  Builder b;
  auto n = b.node("N", {0, 0, 0});
  auto l = b.ground("L", {-30, 0, 30});
  auto r = b.ground("R", {30, 0, 30});
  auto d = b.ground("D", {0, 0, -30});
  b.tendon("left", {n, l});
  b.tendon("right", {n, r});
  b.tendon("down", {n, d});  // the load pushes N toward D: this strand shortens and goes slack
  b.load(n, {0, 0, -50});
  for (auto kind : {SolverKind::newton, SolverKind::relax}) {
    CAPTURE(runtime::to_string(kind));
    const auto res = test::solve(b.m, kind);
    REQUIRE(res.report.converged());
    CHECK(res.elements[2].tension == 0.0);
    const auto& x = res.nodes[0].position;
    const double s = (30 - x[2]) / std::hypot(30.0, 30 - x[2]);  // sin of the strands' angle
    const double tol = kind == SolverKind::newton ? 1e-6 : 0.25;
    CHECK(res.elements[0].tension == Approx(50 / (2 * s)).margin(tol));
    CHECK(res.elements[1].tension == Approx(50 / (2 * s)).margin(tol));
  }
}

TEST_CASE("symmetric rhombus: sides W / (2 sin theta), strut W cot theta",
          "[runtime][closed-form]") {
  Builder b;
  auto top = b.ground("top", {0, 0, 20});
  auto left = b.node("left", {-20, 0, 0});
  auto right = b.node("right", {20, 0, 0});
  auto bottom = b.node("bottom", {0, 0, -20});
  b.tendon("tl", {top, left});
  b.tendon("tr", {top, right});
  b.tendon("bl", {left, bottom});
  b.tendon("br", {right, bottom});
  b.bone("strut", left, right, 1e6);
  b.load(bottom, {0, 0, -30});
  for (auto kind : {SolverKind::newton, SolverKind::relax}) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(b.m, kind);
    REQUIRE(r.report.converged());
    const auto& xl = r.nodes[1].position;
    const auto& xb = r.nodes[3].position;
    const double theta = std::atan2(xl[2] - xb[2], -xl[0]);  // lower sides below horizontal
    const double tol =
        kind == SolverKind::newton ? 1e-6 : 0.25 * (1 / std::sin(theta) + 1 / std::cos(theta));
    for (int e = 0; e < 4; ++e)
      CHECK(r.elements[e].tension == Approx(30 / (2 * std::sin(theta))).margin(tol));
    CHECK(r.elements[4].tension == Approx(-30 / std::tan(theta)).margin(tol));
    CHECK(r.nodes[1].position[0] == Approx(-r.nodes[2].position[0]).margin(1e-3));
  }
}

// A node between two equal force sources is balanced anywhere on their line: a mechanism.
// newton said so; relax printed its start as converged (exit 0) until its converged results
// got newton's mechanism check.
TEST_CASE("relax reports a mechanism as one, as newton does", "[runtime][relax]") {
  for (const SolverKind solver : {SolverKind::newton, SolverKind::relax}) {
    CAPTURE(static_cast<int>(solver));
    Builder b;
    auto a = b.ground("A", {0, 0, 0});
    auto c = b.ground("C", {20, 0, 0});
    auto m = b.node("B", {10, 0, 0});
    b.force_muscle("M1", a, m, 10);
    b.force_muscle("M2", m, c, 10);
    b.the_case();
    const auto res = test::solve(b.m, solver);
    CHECK(res.report.status == runtime::Status::mechanism);
    CHECK(res.report.worst_node == m);
    CHECK(std::abs(res.report.free_direction[0]) == Approx(1).margin(1e-9));
  }
}

TEST_CASE("relax reports not converging honestly", "[runtime][relax]") {
  const auto b = v_cable(20, 40, 40.5, 5);
  runtime::SolverOptions o;
  o.max_iterations = 3;
  const auto r = test::solve(b.m, SolverKind::relax, o);
  CHECK(r.report.status == runtime::Status::max_iterations);
  CHECK_FALSE(r.report.converged());
  CHECK(r.report.residual >= 0.25);
  CHECK(r.report.worst_node.value == 2);
  CHECK(r.report.iterations == 3);
}

TEST_CASE("relax threshold and under-relaxation are options", "[runtime][relax]") {
  const auto b = v_cable(20, 40, 40.5, 5);
  runtime::SolverOptions tight;
  tight.threshold = 1e-6;
  const auto fine = test::solve(b.m, SolverKind::relax, tight);
  REQUIRE(fine.report.converged());
  CHECK(fine.report.residual < 1e-6);
  runtime::SolverOptions slow = tight;
  slow.under_relaxation = 0.1;
  const auto slower = test::solve(b.m, SolverKind::relax, slow);
  REQUIRE(slower.report.converged());
  CHECK(slower.report.iterations > fine.report.iterations);
  const auto newton = test::solve(b.m, SolverKind::newton);
  CHECK(fine.elements[0].tension == Approx(newton.elements[0].tension).margin(1e-5));
}

namespace {

/// A tendon (EA 785 N, rest length `rest` mm) between grounded (-+100, 0, z) mm.
struct Strand {
  Builder b;
  ir::ElementId strand;
  Strand(double z, double rest) {
    auto a = b.ground("A", {-100, 0, z});
    auto c = b.ground("B", {100, 0, z});
    strand = b.tendon("T", {a, c}, 785, rest);
    b.the_case();
  }
  void wrap(ir::SurfaceId s, int8_t side) {
    b.m.elements[strand.index()].wraps.push_back({0, s, side});
  }
};

}  // namespace

TEST_CASE("sphere side -1: the long way under the sphere, 325.99 mm", "[runtime][closed-form]") {
  // S = SPHERE (0,0,0) 50 mm, ends at (-+100, 0, 70) mm. Independently: tangent lengths
  // sqrt(d^2 - r^2) and the arc r (2 pi - theta - 2 acos(r / d)), theta between the ends.
  const double d = std::hypot(100.0, 70.0), r = 50;
  const double phi = 2 * std::numbers::pi - 2 * std::atan2(100.0, 70.0) - 2 * std::acos(r / d);
  const double length = 2 * std::sqrt(d * d - r * r) + r * phi;
  REQUIRE(length == Approx(325.99).margin(0.005));
  for (int8_t side : {int8_t{-1}, int8_t{0}, int8_t{1}}) {
    CAPTURE(int{side});
    Strand s(70, 300);
    s.wrap(s.b.surface(ir::SurfaceKind::sphere, {0, 0, 0}, r), side);
    const auto res = test::solve(s.b.m, SolverKind::newton);
    REQUIRE(res.report.converged());
    if (side >= 0) {  // the short way: the straight line above the sphere, slack
      CHECK(res.elements[0].length == Approx(200));
      CHECK(res.elements[0].tension == 0);
      CHECK_FALSE(res.wraps[0].in_contact);
      continue;
    }
    const double t = 785 * (length - 300) / 300;
    CHECK(res.elements[0].length == Approx(length).epsilon(1e-12));
    CHECK(res.elements[0].tension == Approx(t).epsilon(1e-9));
    REQUIRE(res.wraps[0].in_contact);
    CHECK(res.wraps[0].wrap_angle == Approx(phi).epsilon(1e-12));
    // The sphere pushes the strand down, 2 T sin(phi / 2), straight below its centre.
    const auto& f = res.surfaces[0].reaction;
    CHECK(f[2] == Approx(-2 * t * std::sin(phi / 2)).epsilon(1e-9));
    CHECK(f[0] == Approx(0).margin(1e-9));
    CHECK(f[1] == Approx(0).margin(1e-9));
    CHECK(res.surface_findings.empty());  // honest geometry: no warning
  }
}

TEST_CASE("two cylinders wrapped in sequence: length and the force on each",
          "[runtime][closed-form]") {
  // Y1, Y2: R 20 mm at x = -+30 mm (axis z); ends at x = -+100 mm; side +1 about z passes
  // below both: tangents sqrt(70^2 - 20^2), arcs asin(20/70) of radius 20, the 60 mm bridge.
  const double arc = std::asin(20.0 / 70);
  const double length = 2 * std::sqrt(70.0 * 70 - 20 * 20) + 2 * 20 * arc + 60;
  Strand s(0, 200);
  auto y1 = s.b.surface(ir::SurfaceKind::cylinder, {-30, 0, 0}, 20, {0, 0, 1});
  auto y2 = s.b.surface(ir::SurfaceKind::cylinder, {30, 0, 0}, 20, {0, 0, 1});
  s.wrap(y1, 1);
  s.wrap(y2, 1);
  const double t = 785 * (length - 200) / 200;
  for (auto kind : {SolverKind::newton, SolverKind::relax}) {
    CAPTURE(runtime::to_string(kind));
    const auto res = test::solve(s.b.m, kind);
    REQUIRE(res.report.converged());
    CHECK(res.elements[0].length == Approx(length).epsilon(1e-12));
    CHECK(res.elements[0].tension == Approx(t).epsilon(1e-9));
    REQUIRE(res.wraps.size() == 2);
    CHECK(res.wraps[0].in_contact);
    CHECK(res.wraps[1].in_contact);
    CHECK(res.wraps[0].wrap_angle == Approx(arc).epsilon(1e-9));
    CHECK(res.wraps[1].wrap_angle == Approx(arc).epsilon(1e-9));
    // Force each cylinder applies: T (u_in - u_out), down and toward the middle.
    const auto& f1 = res.surfaces[0].reaction;
    const auto& f2 = res.surfaces[1].reaction;
    CHECK(f1[0] == Approx(t * (std::cos(arc) - 1)).epsilon(1e-9));
    CHECK(f1[1] == Approx(-t * std::sin(arc)).epsilon(1e-9));
    CHECK(f2[0] == Approx(-t * (std::cos(arc) - 1)).epsilon(1e-9));
    CHECK(f2[1] == Approx(-t * std::sin(arc)).epsilon(1e-9));
    CHECK(test::norm(f1) == Approx(2 * t * std::sin(arc / 2)).epsilon(1e-9));
    // The grounds hold the ends against the pull toward the first / last tangent point.
    REQUIRE(res.nodes[0].reaction);
    CHECK((*res.nodes[0].reaction)[0] == Approx(-t * std::cos(arc)).epsilon(1e-9));
    CHECK((*res.nodes[0].reaction)[1] == Approx(t * std::sin(arc)).epsilon(1e-9));
    CHECK(res.surface_findings.empty());
  }
}

// An origin written exactly on its bone's surface (O at distance r from the axis): the wrap
// holds (it was once dropped: the strand hung straight through the cylinder, 0 N on it). A
// quarter turn over the cylinder, then straight down to the load: l = pi r / 2 + drop,
// T = W, and O is pulled along the surface (+x), not into it.
TEST_CASE("an origin on its wrap surface: the strand wraps from there", "[runtime][closed-form]") {
  for (const SolverKind solver : {SolverKind::newton, SolverKind::relax}) {
    CAPTURE(static_cast<int>(solver));
    Builder b;
    const double r = 10, w = 50, ea = 785.398, l0 = 20;
    auto o = b.ground("O", {0, r, 0});
    auto d = b.node("D", {20, -10, 0});
    auto y = b.surface(ir::SurfaceKind::cylinder, {0, 0, 0}, r, {0, 0, 1});
    auto u = b.tendon("U", {o, d}, ea, l0);
    b.m.elements[u.index()].wraps.push_back({0, y, 0});
    b.load(d, {0, -w, 0});
    const auto res = test::solve(b.m, solver);
    REQUIRE(res.report.converged());
    // relax stops at 0.25 N: positions within 0.25 N / (T / l ~ 9 N/mm), forces within 0.5 N.
    const bool newton = solver == SolverKind::newton;
    const double l = l0 * (1 + w / ea), tol = newton ? 1e-9 : 0.05, ftol = newton ? 1e-9 : 0.5;
    CHECK(res.elements[0].tension == Approx(w).margin(ftol));
    CHECK(res.elements[0].length == Approx(l).margin(tol));
    REQUIRE(res.wraps[0].in_contact);
    CHECK(res.wraps[0].wrap_angle == Approx(std::numbers::pi / 2).margin(newton ? 1e-9 : 0.01));
    CHECK(res.nodes[1].position[0] == Approx(r).margin(tol));
    CHECK(res.nodes[1].position[1] == Approx(-(l - std::numbers::pi * r / 2)).margin(tol));
    REQUIRE(res.nodes[0].reaction);
    CHECK((*res.nodes[0].reaction)[0] == Approx(-w).margin(ftol));
    CHECK((*res.nodes[0].reaction)[1] == Approx(0).margin(ftol));
    CHECK(res.surfaces[0].reaction[0] == Approx(w).margin(ftol));
    CHECK(res.surfaces[0].reaction[1] == Approx(w).margin(ftol));
    CHECK(res.surface_findings.empty());
  }
}

TEST_CASE("an end inside its wrap surface, and a strand through a surface it does not wrap",
          "[runtime][closed-form]") {
  // A 20 mm from the axis of a 50 mm cylinder it wraps: the wrap is ignored (straight), and
  // found with depth 30 mm. A second strand passes 10 mm from the centre of a 50 mm sphere
  // it does not wrap: 40 mm deep.
  Builder b;
  auto a = b.ground("A", {20, 0, 0});
  auto c = b.ground("B", {0, 100, 0});
  auto y = b.surface(ir::SurfaceKind::cylinder, {0, 0, 0}, 50, {0, 0, 1});
  auto w = b.tendon("W", {a, c}, 785, 90);
  b.m.elements[w.index()].wraps.push_back({0, y, 0});
  auto p = b.ground("P", {-100, 300, 10});
  auto q = b.ground("Q", {100, 300, 10});
  b.surface(ir::SurfaceKind::sphere, {0, 300, 0}, 50);
  b.tendon("X", {p, q}, 785, 190);
  b.the_case();
  const auto res = test::solve(b.m, SolverKind::newton);
  REQUIRE(res.report.converged());
  CHECK(res.elements[0].length == Approx(std::hypot(20.0, 100.0)));
  REQUIRE(res.surface_findings.size() == 2);
  const auto& inside = res.surface_findings[0];
  CHECK(inside.kind == runtime::SurfaceFinding::Kind::end_inside);
  CHECK(inside.element == w);
  CHECK(inside.node == a);
  CHECK(inside.surface == y);
  CHECK(inside.depth == Approx(30));
  const auto& through = res.surface_findings[1];
  CHECK(through.kind == runtime::SurfaceFinding::Kind::pass_through);
  CHECK(through.element.value == 1);
  CHECK(through.surface.value == 1);
  CHECK(through.depth == Approx(40));
  CHECK(through.radius == 50);
}

TEST_CASE("a wrapped surface that the sequence cannot touch is found, not dropped",
          "[runtime][closed-form]") {
  // S1 (r 10) sits almost inside S2 (r 15, 5 mm along x): the path leaves S1 at a point
  // inside S2, so no path over S2 starts there and S2 stays untouched while the strand
  // runs through it. The finding says the listed wrap was not honoured.
  Strand s(1, 90);
  auto s1 = s.b.surface(ir::SurfaceKind::sphere, {0, 0, 0}, 10);
  auto s2 = s.b.surface(ir::SurfaceKind::sphere, {5, 0, 0}, 15);
  s.b.m.nodes[0].position = {-50, 0, 1};
  s.b.m.nodes[1].position = {50, 0, 1};
  s.wrap(s1, 0);
  s.wrap(s2, 0);
  const auto res = test::solve(s.b.m, SolverKind::newton);
  REQUIRE(res.report.converged());
  REQUIRE(res.wraps.size() == 2);
  CHECK(res.wraps[0].in_contact);
  CHECK_FALSE(res.wraps[1].in_contact);
  REQUIRE(res.surface_findings.size() == 1);
  const auto& f = res.surface_findings[0];
  CHECK(f.kind == runtime::SurfaceFinding::Kind::pass_through);
  CHECK(f.surface == s2);
  CHECK(f.listed);
  CHECK(f.depth > 1);
}
