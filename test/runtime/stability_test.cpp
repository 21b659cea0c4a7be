// The stability check after a converged solve (runtime/stability.hpp; docs/physics.md,
// "Stability"): a saddle of the energy is `unstable`, a minimum stays converged.
#include <catch2/catch.hpp>
#include <cmath>

#include "build.hpp"
#include "runtime/generate.hpp"

using namespace sinew;
using runtime::SolverKind;
using runtime::Status;
using test::Builder;

namespace {

/// The reviewer's buck3: a 10 mm bone A-C (EA ~1e5 N) loaded at C along y by `load_y` N, C
/// held out of plane only by two tendons C-D, C-E at their rest length (785 N each).
ir::Model strut(double load_y) {
  Builder b;
  auto a = b.ground("A", {0, 0, 0});
  auto c = b.node("C", {0, 10, 0});
  auto d = b.ground("D", {10, 10, 0});
  auto e = b.ground("E", {-10, 10, 0});
  b.bone("AC", a, c, 1e5);
  b.tendon("CD", {c, d});
  b.tendon("CE", {c, e});
  b.load(c, {0, load_y, 0});
  return b.m;
}

}  // namespace

TEST_CASE("a strut in compression held sideways by slack-ish tendons is unstable",
          "[runtime][stability]") {
  for (auto kind : {SolverKind::newton, SolverKind::relax}) {
    CAPTURE(runtime::to_string(kind));
    runtime::SolverOptions o;
    o.threshold = 1e-3;
    const auto r = test::solve(strut(-1000), kind, o);
    REQUIRE(r.report.status == Status::unstable);
    CHECK(r.report.worst_node.value == 1);                        // C
    CHECK(std::abs(r.report.free_direction[2]) == Approx(1));     // out of plane
    CHECK(r.elements[0].tension == Approx(-1000).epsilon(1e-3));  // the saddle's numbers kept
    CHECK(r.report.detail.find("N/mm") != std::string::npos);
  }
}

TEST_CASE("the same strut in tension is stable", "[runtime][stability]") {
  for (auto kind : {SolverKind::newton, SolverKind::relax}) {
    CAPTURE(runtime::to_string(kind));
    runtime::SolverOptions o;
    o.threshold = 1e-3;
    const auto r = test::solve(strut(1000), kind, o);
    CHECK(r.report.status == Status::converged);
    CHECK(r.elements[0].tension == Approx(1000).epsilon(1e-3));
  }
}

TEST_CASE("a strut in compression with tendons stiff enough across is stable",
          "[runtime][stability]") {
  // 10 N of compression: -1 N/mm across, against the tendons' pre-tension 2 x 40 / 10 = 8 N/mm.
  Builder b;
  auto a = b.ground("A", {0, 0, 0});
  auto c = b.node("C", {0, 10, 0});
  auto d = b.ground("D", {10, 10, 0});
  auto e = b.ground("E", {-10, 10, 0});
  b.bone("AC", a, c, 1e5);
  b.tendon("CD", {c, d}, 785, 10 / (1 + 40.0 / 785));
  b.tendon("CE", {c, e}, 785, 10 / (1 + 40.0 / 785));
  b.load(c, {0, -10, 0});
  const auto r = test::solve(b.m, SolverKind::newton);
  CHECK(r.report.status == Status::converged);
  CHECK(r.elements[0].tension < -5);
}

TEST_CASE("V-cables and chains in tension are never unstable", "[runtime][stability]") {
  for (double half_angle : {5.0, 30.0, 60.0, 85.0})
    for (double load : {1e-6, 1.0, 1e4}) {
      CAPTURE(half_angle, load);
      Builder b;
      const double s = std::sin(half_angle * M_PI / 180), c = std::cos(half_angle * M_PI / 180);
      auto l = b.ground("L", {-10 * s, 10 * c, 0});
      auto r = b.ground("R", {10 * s, 10 * c, 0});
      auto n = b.node("N", {0, 0, 0});
      b.tendon("NL", {n, l});
      b.tendon("NR", {n, r});
      b.load(n, {0, -load, 0});
      for (auto kind : {SolverKind::newton, SolverKind::relax}) {
        runtime::SolverOptions o;
        o.threshold = std::min(1e-3, load / 10);
        const auto res = test::solve(b.m, kind, o);
        CHECK(res.report.status != Status::unstable);
      }
    }
  for (size_t nodes : {3, 10, 100}) {
    CAPTURE(nodes);
    const ir::Model m = runtime::generate::chain(nodes);
    const auto res = test::solve(m, SolverKind::newton);
    CHECK(res.report.status == Status::converged);
  }
}

TEST_CASE("relax's start posture with a pushed distal bone is unstable, newton flexes it",
          "[runtime][stability]") {
  // The reviewer's p13: DB (19.86 mm) pushed at -39.5 N by the force source M, T loaded.
  Builder b;
  auto q = b.ground("Q", {-30, 0, 0});
  auto p = b.ground("P", {0, 0, 0});
  auto t = b.node("T", {19.855517955725198, 0, 0});
  auto o = b.ground("O", {-47.87444292519539, 9.492005220580753, 0});
  b.bone("PB", q, p, 8e3 * M_PI * 9);
  b.bone("DB", p, t, 8e3 * M_PI * 9);
  auto m = b.force_muscle("M", t, o, 40.05405408035473);
  b.setting(m).force = 40.05405408035473;
  b.load(t, {0, -5.741504781851801, 0});
  const auto relaxed = test::solve(b.m, SolverKind::relax);
  REQUIRE(relaxed.report.status == Status::unstable);
  CHECK(relaxed.report.worst_node.value == 2);  // T
  const auto newton = test::solve(b.m, SolverKind::newton);
  CHECK(newton.report.status == Status::converged);
}
