// newton's strategies and the independent check (docs/physics.md, "What converged means",
// "When newton fails"): a tampered state is refused, stiff elements from 1e9 to 1e30 Pa reach
// the stiff limit's closed form (or fail openly, never converged with a wrong answer).
#include <catch2/catch.hpp>
#include <cmath>

#include "runtime/equilibrium.hpp"
#include "runtime/solvers.hpp"
#include "test/runtime/build.hpp"

namespace sinew::test {
namespace {

using runtime::Status;

constexpr double kPi = 3.14159265358979323846;

/// A V-cable: grounded (-40, 30, 0) and (40, 30, 0), middle node at the origin loaded by
/// 10 N down; both halves 50 mm, prestretched 1 %.
ir::Model v_cable() {
  Builder b;
  const auto a = b.ground("A", {-40, 30, 0}), c = b.ground("C", {40, 30, 0});
  const auto m = b.node("M", {0, 0, 0});
  b.tendon("AM", {a, m}, 785, 49.5);
  b.tendon("CM", {c, m}, 785, 49.5);
  b.load(m, {0, -10, 0});
  return b.m;
}

/// The posture golden (test/golden/cli/posture_joint.sinew): TIP turns about the grounded PIP
/// on the bone DP (25 mm, radius 3 mm, modulus `pascal`); the muscle FL (EA 785.4 N, rest
/// 20 mm) pulls it toward Q = PIP + 50 mm (cos 60, sin 60, 0).
ir::Model posture(double pascal) {
  Builder b;
  const auto pip = b.ground("PIP", {40, 0, 0});
  const auto tip = b.node("TIP", {65, 0, 0});
  const auto q = b.ground("Q", {65, 43.30127018922193, 0});
  b.bone("DP", pip, tip, pascal * 1e-6 * kPi * 9);
  b.tendon("FL", {q, tip}, 1e9 * 1e-6 * kPi * 0.25, 20);
  return b.m;
}

}  // namespace

TEST_CASE("the independent check refuses tensions that are not the laws' or do not balance",
          "[runtime][check]") {
  const ir::Model ir = v_cable();
  const runtime::Model model = runtime::lower(ir, ir::CaseId(0));
  runtime::NewtonSolver solver(model, {});
  REQUIRE(solver.run().converged());
  runtime::Workspace ws = solver.workspace();
  CHECK(runtime::check_equilibrium(model, ws, 1e-9).ok);

  runtime::Workspace wrong_tension = ws;
  wrong_tension.tension[0] += 1e-3;
  const auto law = runtime::check_equilibrium(model, wrong_tension, 1e-9);
  CHECK_FALSE(law.ok);
  CHECK(law.failure == runtime::EquilibriumCheck::Failure::law);
  CHECK(law.element == 0);

  runtime::Workspace moved = ws;
  moved.q[0] += 1e-3;  // 1 um off equilibrium: tensions recomputed there no longer balance
  runtime::evaluate(model, moved);
  const auto statics = runtime::check_equilibrium(model, moved, 1e-9);
  CHECK_FALSE(statics.ok);
  CHECK(statics.failure == runtime::EquilibriumCheck::Failure::statics);
  CHECK(statics.residual > 1e-4);
}

TEST_CASE("a converged solve carries the check's residual and names its strategy",
          "[runtime][check]") {
  const auto r = solve(v_cable(), runtime::SolverKind::newton);
  REQUIRE(r.report.converged());
  CHECK(r.report.checked);
  CHECK(r.report.checked_residual < 1e-9);
  CHECK(r.report.strategy == "newton");
  REQUIRE(r.report.attempts.size() == 1);
  CHECK(r.report.attempts[0].status == Status::converged);
}

TEST_CASE(
    "stiff bones from 1e9 to 1e30 Pa: the closed form of the stiff limit, never a wrong "
    "converged answer",
    "[runtime][stiff]") {
  const double k_muscle = 1e9 * 1e-6 * kPi * 0.25 / 20;  // N/mm
  for (double pascal = 1e9; pascal <= 1.01e30; pascal *= 10) {
    CAPTURE(pascal);
    const ir::Model ir = posture(pascal);
    const double ea_bone = pascal * 1e-6 * kPi * 9;
    // Collinear at equilibrium: the muscle is 50 - 25 (1 + T / EA_b) long, T = k (l - 20).
    const double t = 5 * k_muscle / (1 + 25 * k_muscle / ea_bone);
    const auto r = solve(ir, runtime::SolverKind::newton);
    INFO(r.report.detail << " strategy " << r.report.strategy);
    REQUIRE(r.report.converged());
    CHECK(r.elements[1].tension == Approx(t).epsilon(1e-9));
    const auto& tip = r.nodes[1].position;
    CHECK(std::atan2(tip[1], tip[0] - 40) == Approx(kPi / 3).epsilon(1e-9));
    CHECK(r.elements[0].tension == Approx(t).epsilon(1e-6));  // the bone holds TIP against it
  }
}

TEST_CASE(
    "a straight chain tendon - near-rigid bone - tendon loaded along it: every element carries "
    "the load",
    "[runtime][stiff][check]") {
  // test/cli/stiff_chain/bone_series.sinew: was converged by relax+newton with 0, 0, 0.274 N
  // and the whole load left at N2, within the 3.3e22 Pa bone's law floor (~30 N), S7005.
  const double area = 1e-6 * kPi * 0.25;  // N per Pa, radius 0.5 mm
  const double d[3] = {0.6394, 0.7689, 0};
  const double unit = std::hypot(d[0], d[1]);
  auto at = [&](double s) { return ir::Vec3{s * d[0] / unit, s * d[1] / unit, 0}; };
  const double l0 = 11.80394678237399, l1 = 37.78121476287986, l2 = 7.2230947118227595;
  const double load = 0.2744;
  Builder b;
  const auto n0 = b.ground("N0", at(0)), n1 = b.node("N1", at(l0));
  const auto n2 = b.node("N2", at(l0 + l1)), n3 = b.node("N3", at(l0 + l1 + l2));
  b.tendon("S0", {n0, n1}, 149213.2221719544 * area);
  b.bone("S1", n1, n2, 3.2964638570372567e+22 * area);
  b.tendon("S2", {n2, n3}, 9389152.127436724 * area);
  b.load(n3, at(load));
  const auto r = solve(b.m, runtime::SolverKind::newton);
  INFO(r.report.detail << " strategy " << r.report.strategy);
  REQUIRE(r.report.converged());  // the rigid limit of a series chain is trivial: solved
  CHECK(r.report.strategy == "stiff-limit");
  for (const auto& e : r.elements) CHECK(e.tension == Approx(load).epsilon(1e-6));
  REQUIRE(r.nodes[0].reaction);
  CHECK(norm(*r.nodes[0].reaction) == Approx(load).epsilon(1e-6));
  CHECK(r.report.checked_residual < 1e-7 * load);
}

TEST_CASE(
    "two free nodes joined by a stiff bone, hung from two tendons: the closed form from "
    "1e9 to 1e30 Pa",
    "[runtime][stiff]") {
  // G1 (-40, 30) - L - R - G2 (40, 30); L, R 40 mm apart on the bone, 10 N down on each.
  // Rigid limit, symmetric: L = (-20, y); tendon length l = hypot(20, 30 - y), T = EA (l - L0)
  // / L0 with T (30 - y) / l = 10 N (found by bisection on y); the bone carries 20 T / l.
  const double ea = 785, rest = 35;
  auto excess = [&](double y) {
    const double l = std::hypot(20.0, 30 - y);
    return ea * (l - rest) / rest * (30 - y) / l - 10;
  };
  double lo = 30 - std::sqrt(rest * rest - 400) - 1e-9, hi = -100;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) < 0 ? lo : hi) = mid;
  }
  const double y = 0.5 * (lo + hi), l = std::hypot(20.0, 30 - y);
  const double t = ea * (l - rest) / rest;
  for (double pascal = 1e9; pascal <= 1.01e30; pascal *= 10) {
    CAPTURE(pascal);
    Builder b;
    const auto g1 = b.ground("G1", {-40, 30, 0}), g2 = b.ground("G2", {40, 30, 0});
    const auto left = b.node("L", {-20, 0, 0}), right = b.node("R", {20, 0, 0});
    b.tendon("T1", {g1, left}, ea, rest);
    b.tendon("T2", {g2, right}, ea, rest);
    b.bone("B", left, right, pascal * 1e-6 * kPi * 4);
    b.load(left, {0, -10, 0});
    b.load(right, {0, -10, 0});
    const auto r = solve(b.m, runtime::SolverKind::newton);
    INFO(r.report.detail << " strategy " << r.report.strategy);
    REQUIRE(r.report.converged());
    // Finite stiffness shortens the bone by 20 T / l * 40 / EA: below 1e-6 relative here.
    const double tol = std::min(0.5, std::max(1e-9, 1e3 * 40 / (pascal * 1e-6 * kPi * 4)));
    CHECK(r.elements[0].tension == Approx(t).epsilon(tol));
    CHECK(r.elements[2].tension == Approx(20 * t / l).epsilon(tol));
  }
}

}  // namespace sinew::test
