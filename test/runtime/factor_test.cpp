// newton's two factorisations (runtime/factor.hpp): CHOLMOD's supernodal LL^T must give the
// same equilibrium, mechanisms and unloaded nodes as Eigen's simplicial LDL^T.
#include <catch2/catch.hpp>
#include <cmath>

#include "build.hpp"
#include "runtime/factor.hpp"
#include "runtime/generate.hpp"

using namespace sinew;
using runtime::Factorization;
using runtime::SolverKind;
using runtime::Status;
using test::Builder;

namespace {

runtime::CaseResult solve_with(const ir::Model& m, Factorization f, double tolerance = 1e-9) {
  runtime::SolverOptions o;
  o.factorization = f;
  o.tolerance = tolerance;
  return test::solve(m, SolverKind::newton, o);
}

}  // namespace

TEST_CASE("supernodal and simplicial factorisations reach the same mesh equilibrium",
          "[runtime][newton][factor]") {
  runtime::generate::Options o;
  o.load = 5;
  const ir::Model m = runtime::generate::mesh(20, 15, o);  // 300 nodes, ~900 coordinates
  const auto simplicial = solve_with(m, Factorization::simplicial);
  const auto supernodal = solve_with(m, Factorization::supernodal);
  REQUIRE(simplicial.report.converged());
  REQUIRE(supernodal.report.converged());
  CHECK(supernodal.report.residual < 1e-9);
  double tmax = 0;
  for (const auto& e : simplicial.elements) tmax = std::max(tmax, std::abs(e.tension));
  REQUIRE(tmax > 1);  // the load is carried
  for (size_t e = 0; e < m.elements.size(); ++e)
    CHECK(supernodal.elements[e].tension ==
          Approx(simplicial.elements[e].tension).margin(1e-9 * tmax));
  for (size_t i = 0; i < m.nodes.size(); ++i)
    CHECK(test::dist(supernodal.nodes[i].position, simplicial.nodes[i].position) < 1e-9);
}

TEST_CASE("a mechanism is found on the supernodal path too", "[runtime][newton][factor]") {
  // As in newton_test: N between two 5 N force sources, free along their line; S hangs from N
  // on a slack strand (unloaded, held). The singular LL^T falls back to LDL^T for the check.
  Builder b;
  auto a = b.ground("A", {0, 0, 0});
  auto n = b.node("N", {10, 0, 0});
  auto c = b.ground("C", {20, 0, 0});
  auto s = b.node("S", {10, 5, 0});
  b.force_muscle("left", a, n, 5);
  b.force_muscle("right", n, c, 5);
  b.tendon("hang", {n, s}, 785, 8);
  b.the_case();
  const auto r = solve_with(b.m, Factorization::supernodal);
  REQUIRE(r.report.status == Status::mechanism);
  CHECK(r.report.worst_node.value == 1);
  CHECK(std::abs(r.report.free_direction[0]) == Approx(1).margin(1e-6));
  REQUIRE(r.report.unloaded.size() == 1);
  CHECK(r.report.unloaded[0].value == 3);
}

TEST_CASE("a straight unstressed cable converges on the supernodal path (indefinite steps)",
          "[runtime][newton][factor]") {
  // A V-cable that starts straight: zero lateral stiffness, so the first factorisations fail
  // (LL^T stops at a zero pivot) until the damping makes the matrix definite.
  Builder b;
  auto a = b.ground("A", {0, 0, 0});
  auto n = b.node("N", {10, 0, 0});
  auto c = b.ground("C", {20, 0, 0});
  b.tendon("left", {a, n}, 785, 10);
  b.tendon("right", {n, c}, 785, 10);
  b.load(n, {0, -1, 0});
  const auto simplicial = solve_with(b.m, Factorization::simplicial);
  const auto supernodal = solve_with(b.m, Factorization::supernodal);
  REQUIRE(simplicial.report.converged());
  REQUIRE(supernodal.report.converged());
  CHECK(supernodal.elements[0].tension == Approx(simplicial.elements[0].tension).epsilon(1e-9));
  CHECK(supernodal.nodes[1].position[1] == Approx(simplicial.nodes[1].position[1]).epsilon(1e-9));
}

#ifdef SINEW_HAVE_CHOLMOD
TEST_CASE("CHOLMOD is loaded when a system asks for it: the supernodal backend is taken",
          "[runtime][factor]") {
  // factor.cpp opens libcholmod.so.<major> at the first supernodal ordering (not at start-up):
  // a build with CHOLMOD must then really factorise supernodally, not fall back unseen.
  const int n = 60;  // a 1-D Laplacian plus the identity: positive definite
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < n; ++i) {
    entries.emplace_back(i, i, 3.0);
    if (i + 1 < n) entries.emplace_back(i, i + 1, -1.0), entries.emplace_back(i + 1, i, -1.0);
  }
  runtime::SparseFactor::Sparse full(n, n);
  full.setFromTriplets(entries.begin(), entries.end());
  runtime::SparseFactor factor;
  const std::vector<int> perm = factor.ordering(full, Factorization::supernodal);
  REQUIRE(factor.backend() == runtime::SparseFactor::Backend::supernodal);
  REQUIRE(perm.size() == static_cast<size_t>(n));
}
#endif
