// PHYSICS.md's closed-form checks for node kinds, via points, wrapping and laws; each solved
// by both solvers (check 7: they agree within relax's threshold).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "build.hpp"

using namespace sinew;
using runtime::SolverKind;
using test::Builder;

namespace {

constexpr SolverKind kBoth[] = {SolverKind::newton, SolverKind::relax};
double tol(SolverKind k) { return k == SolverKind::newton ? 1e-6 : 0.25; }

double angle_between(const ir::Vec3& a, const ir::Vec3& b) {
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return std::acos(std::clamp(dot / (test::norm(a) * test::norm(b)), -1.0, 1.0));
}

}  // namespace

TEST_CASE("strand over a fixed cylinder: T = F, normal load 2 T sin(phi/2), length",
          "[runtime][mechanics]") {
  // A grounded left of a cylinder (centre (0, 2), r 5, axis z); B pulled along +x: at
  // equilibrium B's straight part is horizontal, leaving the cylinder at its bottom (0, -3).
  Builder b;
  auto a = b.ground("A", {-20, 0, 0});
  auto end = b.node("B", {20, 0, 0});
  auto cyl = b.surface(ir::SurfaceKind::cylinder, {0, 2, 0}, 5, {0, 0, 1});
  auto e = b.tendon("strand", {a, end}, 785, 40);
  b.m.elements[e.index()].wraps.push_back({0, cyl, 0});
  const double f = 15;
  b.load(end, {f, 0, 0});
  const double d_a = std::hypot(20.0, 2.0);
  const double phi = angle_between({-20, -2, 0}, {0, -5, 0}) - std::acos(5 / d_a);
  for (auto kind : kBoth) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(b.m, kind);
    REQUIRE(r.report.converged());
    CHECK(r.elements[0].tension == Approx(f).margin(tol(kind)));
    REQUIRE(r.wraps.size() == 1);
    CHECK(r.wraps[0].in_contact);
    const double got = r.wraps[0].wrap_angle;
    CHECK(test::norm(r.surfaces[0].reaction) ==
          Approx(2 * r.elements[0].tension * std::sin(got / 2)).epsilon(1e-6));
    if (kind == SolverKind::relax) continue;  // relax's geometry is only as good as 0.25 N / (T/l)
    CHECK(got == Approx(phi).margin(1e-7));
    const auto& xb = r.nodes[1].position;
    CHECK(xb[1] == Approx(-3).margin(1e-7));
    const double length = std::sqrt(d_a * d_a - 25) + 5 * phi + xb[0];
    CHECK(r.elements[0].length == Approx(length).epsilon(1e-9));
  }
}

TEST_CASE("strand over a cylinder, half a turn on a chosen side", "[runtime][mechanics]") {
  Builder b;
  auto a = b.ground("A", {-5, -30, 0});
  auto end = b.node("B", {5, -30, 0});
  auto cyl = b.surface(ir::SurfaceKind::cylinder, {0, 0, 0}, 5, {0, 0, 1});
  auto e = b.tendon("strand", {a, end}, 785, 60 + 5 * std::numbers::pi - 1);
  b.m.elements[e.index()].wraps.push_back({0, cyl, -1});  // over the top
  b.load(end, {0, -10, 0});
  for (auto kind : kBoth) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(b.m, kind);
    REQUIRE(r.report.converged());
    CHECK(r.elements[0].tension == Approx(10).margin(tol(kind)));
    CHECK(r.wraps[0].wrap_angle == Approx(std::numbers::pi).margin(1e-2));
    // Both straight parts vertical: the cylinder takes 2 T upward.
    CHECK(r.surfaces[0].reaction[1] == Approx(2 * r.elements[0].tension).margin(0.05));
    CHECK(r.nodes[1].position[0] == Approx(5).margin(kind == SolverKind::newton ? 1e-6 : 0.2));
  }
}

TEST_CASE("strand over a sphere", "[runtime][mechanics]") {
  // A grounded; B pulled along +x leaves the sphere (centre 0, r 5) at its top (0, 0, 5).
  Builder b;
  auto a = b.ground("A", {-20, 0, 2});
  auto end = b.node("B", {20, 0, 2});
  auto sph = b.surface(ir::SurfaceKind::sphere, {0, 0, 0}, 5);
  auto e = b.tendon("strand", {a, end}, 785, 40);
  b.m.elements[e.index()].wraps.push_back({0, sph, 0});
  b.load(end, {12, 0, 0});
  const double phi = angle_between({-20, 0, 2}, {0, 0, 1}) - std::acos(5 / std::hypot(20.0, 2.0));
  for (auto kind : kBoth) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(b.m, kind);
    REQUIRE(r.report.converged());
    CHECK(r.elements[0].tension == Approx(12).margin(tol(kind)));
    const double got = r.wraps[0].wrap_angle;
    CHECK(test::norm(r.surfaces[0].reaction) ==
          Approx(2 * r.elements[0].tension * std::sin(got / 2)).epsilon(1e-6));
    if (kind == SolverKind::relax) continue;  // geometry within 0.25 N / (T/l) only
    CHECK(r.nodes[1].position[2] == Approx(5).margin(1e-6));
    CHECK(got == Approx(phi).margin(1e-7));
  }
}

TEST_CASE("pulley: equal tension both sides, the ligament carries their vector sum",
          "[runtime][mechanics]") {
  Builder b;
  auto a = b.ground("A", {-30, 0, 0});
  auto p = b.node("P", {0, 0, 10});  // the tendon slides through P
  auto end = b.node("B", {30, 0, 0});
  auto g = b.ground("G", {0, 0, 25});
  b.tendon("tendon", {a, p, end}, 785);
  b.element("pulley", {p, g}, ir::LawKind::tension_linear, 2000, 0, ir::ElementKind::pulley);
  b.load(end, {0, 0, -20});
  for (auto kind : kBoth) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(b.m, kind);
    REQUIRE(r.report.converged());
    const double t = r.elements[0].tension;
    CHECK(t == Approx(20).margin(tol(kind)));  // B hangs straight below P
    const auto& xp = r.nodes[1].position;
    const auto ua = test::sub(r.nodes[0].position, xp), ub = test::sub(r.nodes[2].position, xp);
    const ir::Vec3 sum = {t * (ua[0] / test::norm(ua) + ub[0] / test::norm(ub)),
                          t * (ua[1] / test::norm(ua) + ub[1] / test::norm(ub)),
                          t * (ua[2] / test::norm(ua) + ub[2] / test::norm(ub))};
    CHECK(r.elements[1].tension == Approx(test::norm(sum)).margin(tol(kind)));
  }
}

TEST_CASE("insertion at t: the bone's end reactions are (1 - t) F and t F",
          "[runtime][mechanics]") {
  Builder b;
  auto a = b.ground("a", {0, 0, 0});
  auto c = b.ground("b", {40, 0, 0});
  auto bone = b.bone("bone", a, c);
  auto ins = b.node("I", {12, 0, 0}, ir::NodeKind::insertion);
  b.m.nodes[ins.index()].bone = bone;
  b.m.nodes[ins.index()].t = 0.3;
  auto end = b.node("E", {12, 0, -30});
  b.tendon("tendon", {ins, end});
  const double f = 25;
  b.load(end, {0, 0, -f});
  for (auto kind : kBoth) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(b.m, kind);
    REQUIRE(r.report.converged());
    CHECK(r.elements[1].tension == Approx(f).margin(tol(kind)));
    REQUIRE(r.nodes[0].reaction);
    REQUIRE(r.nodes[1].reaction);
    CHECK((*r.nodes[0].reaction)[2] == Approx(0.7 * f).margin(tol(kind)));
    CHECK((*r.nodes[1].reaction)[2] == Approx(0.3 * f).margin(tol(kind)));
    REQUIRE(r.nodes[2].reaction);  // the bone holds the insertion against the tendon's pull
    CHECK((*r.nodes[2].reaction)[2] == Approx(f).margin(tol(kind)));
    CHECK(r.nodes[2].position[0] == Approx(12));
  }
}

TEST_CASE("hinged bar pulled at its tip: angle and hinge reaction by statics",
          "[runtime][mechanics]") {
  // Bar O-P of length 30 from a grounded pivot; P is a hinge node moving in the xz plane
  // (axis y). A load (H, Fy, -W) at P: the bar lines up with (H, -W); the hinge takes Fy.
  Builder b;
  auto o = b.ground("O", {0, 0, 0});
  auto p = b.node("P", {30, 0, 0}, ir::NodeKind::hinge);
  b.m.nodes[p.index()].axis = {0, 1, 0};
  b.bone("bar", o, p, 1e5);
  const double h = 8, w = 6, fy = 3;
  b.load(p, {h, fy, -w});
  for (auto kind : kBoth) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(b.m, kind);
    REQUIRE(r.report.converged());
    const auto& x = r.nodes[1].position;
    // relax: a 0.25 N residual against the tip's lateral stiffness |F| / L leaves 0.25 / |F| rad.
    CHECK(std::atan2(-x[2], x[0]) ==
          Approx(std::atan2(w, h)).margin(kind == SolverKind::newton ? 1e-9 : 0.25 / 10 * 1.2));
    CHECK(x[1] == 0.0);
    CHECK(r.elements[0].tension == Approx(std::hypot(h, w)).margin(tol(kind)));
    REQUIRE(r.nodes[0].reaction);
    CHECK((*r.nodes[0].reaction)[0] == Approx(-h).margin(tol(kind)));
    CHECK((*r.nodes[0].reaction)[2] == Approx(w).margin(tol(kind)));
    REQUIRE(r.nodes[1].reaction);
    CHECK((*r.nodes[1].reaction)[1] == Approx(-fy).margin(1e-9));
  }
}

TEST_CASE("hinge with a derived axis moves in the plane of its links", "[runtime][mechanics]") {
  Builder b;
  auto o = b.ground("O", {0, 0, 0});
  auto p = b.node("P", {30, 0, 0}, ir::NodeKind::hinge);  // axis from links O-P and P-Q
  auto q = b.ground("Q", {30, 0, 30});
  b.bone("bar", o, p, 1e5);
  b.tendon("t", {p, q}, 785, 25);
  b.load(p, {0, 5, -2});
  const auto r = test::solve(b.m, SolverKind::newton);
  REQUIRE(r.report.converged());
  CHECK(r.nodes[1].position[1] == 0.0);  // the y load goes to the hinge, not into motion
}

TEST_CASE("slider: moves along its line only, by statics", "[runtime][mechanics]") {
  // S slides along x; a tendon to G = (0, 10, 0) pulls it back against a load +F along x.
  Builder b;
  auto s = b.node("S", {10, 0, 0}, ir::NodeKind::slider);
  b.m.nodes[s.index()].axis = {1, 0, 0};
  auto g = b.ground("G", {0, 10, 0});
  const double l0 = std::hypot(10.0, 10.0);
  b.tendon("t", {s, g}, 785, l0);
  const double f = 30;
  b.load(s, {f, 0, 0});
  double lo = 10, hi = 40;  // T(x) x / l = F by bisection
  for (int i = 0; i < 200; ++i) {
    const double x = 0.5 * (lo + hi), l = std::hypot(x, 10.0);
    (785 * (l - l0) / l0 * x / l < f ? lo : hi) = x;
  }
  for (auto kind : kBoth) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(b.m, kind);
    REQUIRE(r.report.converged());
    const auto& x = r.nodes[0].position;
    CHECK(x[0] == Approx(lo).margin(kind == SolverKind::newton ? 1e-8 : 0.05));
    CHECK(x[1] == 0.0);
    CHECK(x[2] == 0.0);
    REQUIRE(r.nodes[0].reaction);  // the rail holds the tendon's y pull
    const double t = r.elements[0].tension;
    CHECK((*r.nodes[0].reaction)[1] == Approx(-t * 10 / r.elements[0].length).margin(tol(kind)));
  }
}

TEST_CASE("toe-region strand: strain from the inverse of the toe law", "[runtime][mechanics]") {
  Builder b;
  auto a = b.ground("A", {0, 0, 0});
  auto end = b.node("B", {0, 0, -50});
  const double area = 0.785, ea = 1200 * area;
  auto e = b.element("tendon", {a, end}, ir::LawKind::toe_linear, ea);
  b.m.elements[e.index()].law.params = {0.02, 0.874};
  const double f = 5;  // toe ends at 16 MPa x 0.785 = 12.6 N: 5 N is inside the toe
  b.load(end, {0, 0, -f});
  const double t_toe = 16 * area, c = 0.874;
  const double strain = 0.02 / c * std::log(1 + f * (std::exp(c) - 1) / t_toe);
  for (auto kind : kBoth) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(b.m, kind);
    REQUIRE(r.report.converged());
    CHECK(r.elements[0].tension == Approx(f).margin(tol(kind)));
    CHECK(r.elements[0].length ==
          Approx(50 * (1 + strain)).margin(kind == SolverKind::newton ? 1e-8 : 0.05));
  }
}

TEST_CASE("contact: a node pressed on a sphere, the sphere pushes back", "[runtime][mechanics]") {
  Builder b;
  auto a = b.ground("A", {-20, 0, 0});
  auto c = b.ground("B", {20, 0, 0});
  auto n = b.node("N", {0, 0, 0});
  auto sph = b.surface(ir::SurfaceKind::sphere, {0, 0, -10}, 9);  // top at z = -1
  b.m.nodes[n.index()].contacts.push_back(sph);
  b.tendon("l", {a, n}, 785, 20);
  b.tendon("r", {n, c}, 785, 20);
  b.load(n, {0, 0, -10});
  const double l = std::hypot(20.0, 1.0), t = 785 * (l - 20) / 20;
  for (auto kind : kBoth) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(b.m, kind);
    REQUIRE(r.report.converged());
    CHECK(r.nodes[2].position[2] == Approx(-1).margin(1e-6));
    CHECK(r.elements[0].tension == Approx(t).margin(kind == SolverKind::newton ? 1e-6 : 0.25));
    CHECK(r.surfaces[0].reaction[2] == Approx(10 - 2 * t / l).margin(tol(kind)));
    REQUIRE(r.nodes[2].contact);
    CHECK((*r.nodes[2].contact)[2] == Approx(r.surfaces[0].reaction[2]));
  }
}

// The mechanism check beside a contact: the contact's normal spring (10^4 times the largest
// stiffness) must not hide the real but small stiffness of a node sliding along its surface
// (the T / l of its strands: here 0.1 N/mm against a 5e9 N/mm spring), as it did in the
// extensor's Model 2 at +-10 mm (node G between two 0.157 N strands: a false S7002). A node
// that nothing holds along its surface stays a mechanism (and a contact node that no element
// reaches no longer corrupts the heap: its normal spring was outside the Hessian's pattern).
TEST_CASE("contact: a node sliding on its sphere is held by its strands, not a mechanism",
          "[runtime][mechanics]") {
  // ea_m 31.4 N: a soft, sagging part elsewhere. The pressed node's exact stiffness along
  // the sphere is negative (-N / R); damping every coordinate until it turned definite made
  // the soft part crawl to the iteration cap (S7001 at M) instead of S7002 at N.
  for (const auto& [strands, ea_m] : {std::pair{true, 1e7}, std::pair{false, 1e7},
                                      std::pair{true, 31.4}, std::pair{false, 31.4}}) {
    CAPTURE(strands, ea_m);
    Builder b;
    auto n = b.node("N", {0, 0, -1});
    auto sph = b.surface(ir::SurfaceKind::sphere, {0, 0, -10}, 9);  // top at z = -1
    b.m.nodes[n.index()].contacts.push_back(sph);
    if (strands) {
      b.tendon("l", {b.ground("A", {-20, 0, 0}), n}, 785, 20);
      b.tendon("r", {n, b.ground("B", {20, 0, 0})}, 785, 20);
    }
    auto m = b.node("M", {0, 50, 0});  // a stiff part elsewhere: it sets the spring's scale
    b.tendon("s1", {b.ground("C", {-20, 50, 0}), m}, ea_m, 19.99);
    b.tendon("s2", {m, b.ground("D", {20, 50, 0})}, ea_m, 19.99);
    b.load(m, {0, 0, -1});
    b.load(n, {0, 0, -10});
    const auto r = test::solve(b.m, SolverKind::newton);
    if (strands) {
      INFO(r.report.detail);
      REQUIRE(r.report.converged());
      const double l = std::hypot(20.0, 1.0);
      CHECK(r.elements[0].tension == Approx(785 * (l - 20) / 20).margin(1e-6));
    } else {
      CHECK(r.report.status == runtime::Status::mechanism);
      CHECK(r.report.worst_node == n);
    }
  }
}

TEST_CASE("contact released when the load pulls away", "[runtime][mechanics]") {
  Builder b;
  auto a = b.ground("A", {-20, 0, 0});
  auto c = b.ground("B", {20, 0, 0});
  auto n = b.node("N", {0, 0, -1});
  auto sph = b.surface(ir::SurfaceKind::sphere, {0, 0, -10}, 9);
  b.m.nodes[n.index()].contacts.push_back(sph);
  b.tendon("l", {a, n}, 785, 20);
  b.tendon("r", {n, c}, 785, 20);
  b.load(n, {0, 0, 10});  // upward: N leaves the sphere
  const auto r = test::solve(b.m, SolverKind::newton);
  REQUIRE(r.report.converged());
  CHECK(r.nodes[2].position[2] > 0);
  CHECK(r.surfaces[0].reaction[2] == 0.0);
  REQUIRE(r.nodes[2].contact);
  CHECK(test::norm(*r.nodes[2].contact) == 0.0);
}

TEST_CASE("forces mode holds the bones and reports joint reactions", "[runtime][mechanics]") {
  // A free bone a-b (it would fly off in posture mode) with a tendon pulling at b.
  Builder b;
  auto a = b.node("a", {0, 0, 0});
  auto c = b.node("b", {40, 0, 0});
  b.bone("bone", a, c);
  auto g = b.ground("G", {40, 0, -30});
  auto m = b.force_muscle("muscle", c, g, 18);
  (void)m;
  b.the_case().mode = ir::ProblemMode::forces;
  const auto r = test::solve(b.m, SolverKind::newton);
  REQUIRE(r.report.converged());
  REQUIRE(r.nodes[1].reaction);
  CHECK((*r.nodes[1].reaction)[2] == Approx(18));
  CHECK(r.nodes[1].position[0] == 40.0);
}

TEST_CASE("anchored sphere: the strand's push goes to its anchor node", "[runtime][mechanics]") {
  Builder b;
  auto a = b.ground("A", {-20, 0, 2});
  auto end = b.node("B", {20, 0, 2});
  auto centre = b.ground("C", {0, 0, 0});
  auto sph = b.surface(ir::SurfaceKind::sphere, {0, 0, 0}, 5);
  b.m.surfaces[sph.index()].anchor_a = centre;
  auto e = b.tendon("strand", {a, end}, 785, 40);
  b.m.elements[e.index()].wraps.push_back({0, sph, 0});
  b.load(end, {12, 0, 0});
  const auto r = test::solve(b.m, SolverKind::newton);
  REQUIRE(r.report.converged());
  REQUIRE(r.nodes[2].reaction);
  for (int i = 0; i < 3; ++i)
    CHECK((*r.nodes[2].reaction)[i] == Approx(r.surfaces[0].reaction[i]).margin(1e-9));
  CHECK(test::norm(r.surfaces[0].reaction) > 1);
}

TEST_CASE("anchored cylinder follows its bone and loads both ends", "[runtime][mechanics]") {
  // The cylinder's axis runs along bone p-q (z); a strand wraps it as in the fixed case.
  Builder b;
  auto p = b.ground("p", {0, 2, -10});
  auto q = b.ground("q", {0, 2, 10});
  b.bone("bone", p, q);
  auto a = b.ground("A", {-20, 0, 0});
  auto end = b.node("B", {20, 0, 0});
  auto cyl = b.surface(ir::SurfaceKind::cylinder, {0, 0, 0}, 5, {1, 0, 0});  // overridden
  b.m.surfaces[cyl.index()].anchor_a = p;
  b.m.surfaces[cyl.index()].anchor_b = q;
  auto e = b.tendon("strand", {a, end}, 785, 40);
  b.m.elements[e.index()].wraps.push_back({0, cyl, 0});
  b.load(end, {15, 0, 0});
  const auto r = test::solve(b.m, SolverKind::newton);
  REQUIRE(r.report.converged());
  CHECK(r.nodes[3].position[1] == Approx(-3).margin(1e-7));  // as over the fixed cylinder
  REQUIRE(r.nodes[0].reaction);
  REQUIRE(r.nodes[1].reaction);
  // The contact is at z = 0, midway: each end of the bone takes half the push.
  for (int i = 0; i < 2; ++i)
    CHECK((*r.nodes[0].reaction)[i] == Approx((*r.nodes[1].reaction)[i]).margin(1e-6));
  CHECK((*r.nodes[0].reaction)[1] + (*r.nodes[1].reaction)[1] ==
        Approx(r.surfaces[0].reaction[1]).margin(1e-6));
}

TEST_CASE("Hill muscle holds a load at its force-length balance", "[runtime][mechanics]") {
  Builder b;
  auto top = b.ground("top", {0, 0, 0});
  auto end = b.node("end", {0, 0, -20});
  auto mus = b.element("hill", {top, end}, ir::LawKind::hill, 0, 20, ir::ElementKind::muscle);
  b.m.elements[mus.index()].law.params = {100, 20, 0.45, 0.0};  // F_max, L_opt, width, passive
  b.setting(mus).activation = 0.5;
  b.load(end, {0, 0, -30});  // below 0.5 x 100 N at L_opt: the muscle shortens
  for (auto kind : kBoth) {
    CAPTURE(runtime::to_string(kind));
    const auto r = test::solve(b.m, kind);
    REQUIRE(r.report.converged());
    CHECK(r.elements[0].tension == Approx(30).margin(tol(kind)));
    // Active force 50 exp(-x^2) = 30 on the stable, ascending limb l < L_opt (on the
    // descending limb dT/dl < 0: that balance is unstable).
    const double x = std::sqrt(-std::log(30.0 / 50.0)) * 0.45;
    CHECK(r.elements[0].length ==
          Approx(20 * (1 - x)).margin(kind == SolverKind::newton ? 1e-6 : 0.3));
  }
}
