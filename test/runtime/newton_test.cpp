// The Newton solver: mechanisms, generated networks, agreement with relax.
#include <catch2/catch.hpp>
#include <cmath>

#include "build.hpp"
#include "runtime/generate.hpp"

using namespace sinew;
using runtime::SolverKind;
using runtime::Status;
using test::Builder;

TEST_CASE("a node held only by a slack strand is a mechanism", "[runtime][newton]") {
  Builder b;
  auto a = b.ground("A", {0, 0, 0});
  auto n = b.node("N", {10, 0, 0});
  b.tendon("loose", {a, n}, 785, 15);  // rest 15 mm over a 10 mm gap: slack
  b.the_case();
  const auto r = test::solve(b.m, SolverKind::newton);
  CHECK(r.report.status == Status::mechanism);
  CHECK(r.report.worst_node.value == 1);
  CHECK(test::norm(r.report.free_direction) == Approx(1));
  CHECK_FALSE(r.report.detail.empty());
}

TEST_CASE("a straight unloaded chain is a mechanism across its line", "[runtime][newton]") {
  Builder b;
  auto a = b.ground("A", {0, 0, 0});
  auto m = b.node("M", {10, 0, 0});
  auto c = b.ground("C", {20, 0, 0});
  b.tendon("l", {a, m});
  b.tendon("r", {m, c});
  b.the_case();
  const auto r = test::solve(b.m, SolverKind::newton);
  REQUIRE(r.report.status == Status::mechanism);
  CHECK(r.report.worst_node.value == 1);
  CHECK(std::abs(r.report.free_direction[0]) < 1e-6);  // free across, stiff along the line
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
