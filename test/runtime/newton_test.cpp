// The Newton solver: mechanisms, generated networks, agreement with relax.
#include <catch2/catch.hpp>
#include <cmath>

#include "build.hpp"
#include "runtime/generate.hpp"

using namespace sinew;
using runtime::SolverKind;
using runtime::Status;
using test::Builder;

TEST_CASE("a node held only by a slack strand carries no force: held, listed, no mechanism",
          "[runtime][newton]") {
  Builder b;
  auto a = b.ground("A", {0, 0, 0});
  b.node("N", {10, 0, 0});
  b.tendon("loose", {a, ir::NodeId(1)}, 785, 15);  // rest 15 mm over a 10 mm gap: slack
  b.the_case();
  const auto r = test::solve(b.m, SolverKind::newton);
  REQUIRE(r.report.status == Status::converged);
  REQUIRE(r.report.unloaded.size() == 1);
  CHECK(r.report.unloaded[0].value == 1);
  CHECK(r.elements[0].tension == 0);
  CHECK(test::dist(r.nodes[1].position, {10, 0, 0}) == 0);   // held where it started
  const auto relaxed = test::solve(b.m, SolverKind::relax);  // relax lists it too
  REQUIRE(relaxed.report.status == Status::converged);
  REQUIRE(relaxed.report.unloaded.size() == 1);
  CHECK(relaxed.report.unloaded[0].value == 1);
}

// Closed form: A grounded, N pulled by 10 N along +x through AN (EA 785 N, L0 10 mm), so
// T = 10 N and N sits at x = 10 (1 + 10 / 785) mm; S hangs from N on NS (L0 15 mm over a
// ~9.9 mm gap: slack), and S2 from S on another slack strand: a chain of unloaded nodes.
TEST_CASE("a slack chain hanging from a loaded node: exact tensions, the chain held",
          "[runtime][newton]") {
  Builder b;
  auto a = b.ground("A", {0, 0, 0});
  auto n = b.node("N", {10, 0, 0});
  auto s = b.node("S", {20, 0, 0});
  auto s2 = b.node("S2", {20, 5, 0});
  b.tendon("AN", {a, n}, 785, 10);
  b.tendon("NS", {n, s}, 785, 15);
  b.tendon("SS2", {s, s2}, 785, 8);
  b.load(n, {10, 0, 0});
  for (auto kind : {SolverKind::newton, SolverKind::relax}) {
    runtime::SolverOptions o;
    o.threshold = 1e-6;
    const auto r = test::solve(b.m, kind, o);
    CAPTURE(runtime::to_string(kind));
    REQUIRE(r.report.converged());
    CHECK(r.elements[0].tension == Approx(10).epsilon(1e-6));
    CHECK(r.nodes[1].position[0] == Approx(10 * (1 + 10.0 / 785)).epsilon(1e-6));
    CHECK(r.elements[1].tension == 0);
    CHECK(r.elements[2].tension == 0);
    CHECK(test::dist(r.nodes[2].position, {20, 0, 0}) == 0);
    CHECK(test::dist(r.nodes[3].position, {20, 5, 0}) == 0);
    if (kind == SolverKind::newton) {
      REQUIRE(r.report.unloaded.size() == 2);  // N has a taut strand: determined
      CHECK(r.report.unloaded[0].value == 2);
      CHECK(r.report.unloaded[1].value == 3);
    }
  }
}

TEST_CASE("a straight unstressed chain carries no force: its middle node is unloaded",
          "[runtime][newton]") {
  // Stiff along the line but free across it at 0 N: any small sideways position is an
  // equilibrium to first order, and every tension (0 N) is exact.
  Builder b;
  auto a = b.ground("A", {0, 0, 0});
  auto m = b.node("M", {10, 0, 0});
  auto c = b.ground("C", {20, 0, 0});
  b.tendon("l", {a, m});
  b.tendon("r", {m, c});
  b.the_case();
  const auto r = test::solve(b.m, SolverKind::newton);
  REQUIRE(r.report.status == Status::converged);
  REQUIRE(r.report.unloaded.size() == 1);
  CHECK(r.report.unloaded[0].value == 1);
}

TEST_CASE("a loaded node free along its line is still a mechanism", "[runtime][newton]") {
  // Two 5 N force sources pull N toward A and toward C: balanced wherever N is on the line,
  // with nothing resisting a move along it (force sources have no stiffness). Loaded: S7002.
  Builder b;
  auto a = b.ground("A", {0, 0, 0});
  auto n = b.node("N", {10, 0, 0});
  auto c = b.ground("C", {20, 0, 0});
  b.force_muscle("left", a, n, 5);
  b.force_muscle("right", n, c, 5);
  b.the_case();
  const auto r = test::solve(b.m, SolverKind::newton);
  REQUIRE(r.report.status == Status::mechanism);
  CHECK(r.report.worst_node.value == 1);
  CHECK(std::abs(r.report.free_direction[0]) == Approx(1).margin(1e-6));  // along the line
  CHECK(r.report.unloaded.empty());
  CHECK_FALSE(r.report.detail.empty());
}

TEST_CASE("a load on a node nothing holds: no equilibrium, the direction named",
          "[runtime][newton]") {
  // O carries 1 N along y and touches no element: newton cannot balance it and stops at its
  // cap; the report says the stiffness along the load is zero there.
  Builder b;
  auto a = b.ground("A", {0, 0, 0});
  auto n = b.node("B", {10, 0, 0});
  auto o = b.node("O", {20, 0, 0});
  b.tendon("T", {a, n}, 785, 9);
  b.load(o, {0, 1, 0});
  runtime::SolverOptions opt;
  opt.max_iterations = 50;
  const auto r = test::solve(b.m, SolverKind::newton, opt);
  REQUIRE(r.report.status == Status::max_iterations);
  CHECK(r.report.worst_node.value == 2);
  CHECK(r.report.residual == Approx(1));
  CHECK(std::abs(r.report.free_direction[1]) == Approx(1).margin(1e-9));
  CHECK(r.report.detail.find("nothing holds that node along (0, 1, 0)") != std::string::npos);
}

TEST_CASE("a mechanism next to an unloaded node is reported, the unloaded node listed",
          "[runtime][newton]") {
  // As above, plus a node S hanging from N on a slack strand: S is held, N still free.
  Builder b;
  auto a = b.ground("A", {0, 0, 0});
  auto n = b.node("N", {10, 0, 0});
  auto c = b.ground("C", {20, 0, 0});
  auto s = b.node("S", {10, 5, 0});
  b.force_muscle("left", a, n, 5);
  b.force_muscle("right", n, c, 5);
  b.tendon("hang", {n, s}, 785, 8);
  b.the_case();
  const auto r = test::solve(b.m, SolverKind::newton);
  REQUIRE(r.report.status == Status::mechanism);
  CHECK(r.report.worst_node.value == 1);
  REQUIRE(r.report.unloaded.size() == 1);
  CHECK(r.report.unloaded[0].value == 3);
}

TEST_CASE("a taut V-cable is not a mechanism", "[runtime][newton]") {
  Builder b;
  auto a = b.ground("A", {0, 0, 0});
  auto m = b.node("M", {10, 0, -3});
  auto c = b.ground("C", {20, 0, 0});
  b.tendon("l", {a, m}, 785, 10);
  b.tendon("r", {m, c}, 785, 10);
  b.load(m, {0, 0, -5});
  const auto r = test::solve(b.m, SolverKind::newton);
  CHECK(r.report.status == Status::converged);
  CHECK(r.report.iterations < 30);
}

TEST_CASE("newton reports max_iterations when capped", "[runtime][newton]") {
  const auto m = runtime::generate::chain(30);
  runtime::SolverOptions o;
  o.max_iterations = 1;
  const auto r = test::solve(m, SolverKind::newton, o);
  CHECK(r.report.status == Status::max_iterations);
  CHECK(r.report.residual > 1e-9);
  CHECK(r.report.worst_node.valid());
}

TEST_CASE("generated networks: newton converges and agrees with relax", "[runtime][newton]") {
  runtime::generate::Options o;
  o.prestretch = 0.01;
  // relax stops on node residuals; in a shallow cable or net a 0.25 N residual per node
  // leaves tensions off by more (2 N on this chain, docs/physics.md), so those two are
  // compared at a 0.01 N threshold, the tree at the default one.
  struct Net {
    ir::Model model;
    double threshold, margin;
  };
  const Net nets[] = {{runtime::generate::chain(12, o), 1e-2, 0.1},
                      {runtime::generate::mesh(5, 4, o), 1e-2, 0.1},
                      {runtime::generate::tree(4, o), 0.25, 0.25}};
  for (const auto& net : nets) {
    const ir::Model& m = net.model;
    CAPTURE(m.nodes.size());
    const auto newton = test::solve(m, SolverKind::newton);
    REQUIRE(newton.report.converged());
    CHECK(newton.report.residual < 1e-9);
    CHECK(newton.report.iterations < 20);
    runtime::SolverOptions relax_options;
    relax_options.threshold = net.threshold;
    const auto relax = test::solve(m, SolverKind::relax, relax_options);
    REQUIRE(relax.report.converged());
    CHECK(relax.report.iterations > 10 * newton.report.iterations);
    for (size_t e = 0; e < m.elements.size(); ++e)
      CHECK(relax.elements[e].tension == Approx(newton.elements[e].tension).margin(net.margin));
  }
}

TEST_CASE("generated networks have the requested size", "[runtime][generate]") {
  CHECK(runtime::generate::chain(100).nodes.size() == 100);
  CHECK(runtime::generate::mesh(10, 10).nodes.size() == 100);
  CHECK(runtime::generate::tree(5).nodes.size() == 31);
  const auto big = runtime::generate::mesh(30, 30);
  const auto r = test::solve(big, SolverKind::newton);
  CHECK(r.report.converged());
}

TEST_CASE("newton stops at the rounding floor when the tolerance is below it",
          "[runtime][newton]") {
  // 1e-14 N on a 1000-node chain (tensions ~1e3 N, x up to 1e4 mm) is below what doubles
  // resolve: newton stops when every node's residual is within its rounding floor, converged
  // with the floor reported (S7005 in the driver), never at its 500-iteration cap.
  runtime::generate::Options g;
  g.prestretch = 0.01;
  const auto m = runtime::generate::chain(1000, g);
  runtime::SolverOptions o;
  o.tolerance = 1e-14;
  const auto r = test::solve(m, SolverKind::newton, o);
  INFO(runtime::to_string(r.report.status) << ": " << r.report.detail);
  REQUIRE(r.report.converged());
  CHECK(r.report.floor > o.tolerance);
  CHECK(r.report.residual > o.tolerance);
  CHECK(r.report.residual < 1e-9);
  CHECK(r.report.iterations < 50);
  CHECK(r.report.detail.find("below the rounding floor") != std::string::npos);
  // The same chain to 1e-9 N converges in the ordinary way: no floor.
  const auto plain = test::solve(m, SolverKind::newton);
  REQUIRE(plain.report.converged());
  CHECK(plain.report.floor == 0);
  CHECK(plain.report.residual < 1e-9);
}
