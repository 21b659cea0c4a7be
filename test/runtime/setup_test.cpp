// newton's kept set-up (runtime/newton_setup.hpp, setup_cache.hpp): keyed by exactly what it
// reads (a change of numbers keeps the shape, a change of path, kind, contact or of which
// insertion weights are zero does not), and a solve on a kept set-up equal to a fresh one bit
// for bit, on both factorisation backends; the kept solver (KeptSolver) reads the numbers its
// set-up took from the model again at every solve.
#include <catch2/catch.hpp>
#include <thread>
#include <vector>

#include "runtime/generate.hpp"
#include "runtime/kept.hpp"
#include "runtime/newton_setup.hpp"
#include "runtime/setup_cache.hpp"
#include "runtime/solvers.hpp"
#include "runtime/strategy.hpp"
#include "test/runtime/build.hpp"
#include "test/runtime/identical.hpp"

namespace sinew::test {
namespace {

using runtime::Factorization;
namespace gen = runtime::generate;

const std::optional<ir::CaseId> kFirst = ir::CaseId(0);

/// Free P, Q joined by a bone and held by tendons; an insertion I on the bone at `t` pulled
/// by a loaded node E. `load`: N down at E.
ir::Model with_insertion(double t, double load = 10) {
  Builder b;
  const auto g1 = b.ground("G1", {0, 0, 0}), g2 = b.ground("G2", {40, 0, 0});
  const auto p = b.node("P", {0, 0, -10}), q = b.node("Q", {40, 0, -10});
  const auto bone = b.bone("bone", p, q);
  b.tendon("T1", {g1, p});
  b.tendon("T2", {g2, q});
  const auto ins = b.node("I", {40 * t, 0, -10}, ir::NodeKind::insertion);
  b.m.nodes[ins.index()].bone = bone;
  b.m.nodes[ins.index()].t = t;
  const auto e = b.node("E", {40 * t, 0, -40});
  b.tendon("T3", {ins, e});
  b.load(e, {0, 0, -load});
  return b.m;
}

runtime::Shape shape(const ir::Model& m, Factorization f = Factorization::automatic) {
  return runtime::shape_of(runtime::lower(m, kFirst), f);
}

}  // namespace

TEST_CASE("a set-up's shape changes with the network, not with its numbers", "[runtime][setup]") {
  const runtime::Shape base = shape(with_insertion(0.3));
  CHECK(shape(with_insertion(0.3, 25)) == base);  // another load
  CHECK(shape(with_insertion(0.6)) == base);      // the insertion moved along its bone
  gen::Options stiff;
  stiff.ea = 2e4;
  CHECK(shape(gen::chain(12, stiff)) == shape(gen::chain(12)));  // another EA
  CHECK_FALSE(shape(with_insertion(0.0)) == base);  // weight 0: the insertion is P alone
  CHECK_FALSE(shape(with_insertion(0.3), Factorization::simplicial) == base);
  CHECK_FALSE(shape(gen::chain(13)) == shape(gen::chain(12)));
  ir::Model held = with_insertion(0.3);
  held.nodes[2].kind = ir::NodeKind::grounded;  // P held: its coordinates go
  CHECK_FALSE(shape(held) == base);
  ir::Model rerouted = with_insertion(0.3);
  rerouted.elements[2].path = {ir::NodeId(1), ir::NodeId(2)};  // T2 to P instead of Q
  CHECK_FALSE(shape(rerouted) == base);
  Builder b{with_insertion(0.3)};
  b.m.nodes[5].contacts.push_back(b.surface(ir::SurfaceKind::sphere, {20, 0, -60}, 5));
  CHECK_FALSE(shape(b.m) == base);  // E may touch a surface
}

TEST_CASE("a solve on a kept set-up is the fresh solve, bit for bit", "[runtime][setup]") {
  struct Family {
    const char* name;
    ir::Model first, second;  // the same shape, other numbers
    Factorization mode;
  };
  gen::Options heavy;
  heavy.load = 3;
  heavy.prestretch = 0.01;
  std::vector<Family> families;
  families.push_back({"chain", gen::chain(30), gen::chain(30, heavy), Factorization::automatic});
  families.push_back({"tree", gen::tree(5), gen::tree(5, heavy), Factorization::automatic});
  families.push_back({"mesh", gen::mesh(7, 7), gen::mesh(7, 7, heavy), Factorization::automatic});
  families.push_back(
      {"mesh, supernodal", gen::mesh(9, 9), gen::mesh(9, 9, heavy), Factorization::supernodal});
  families.push_back(
      {"insertion", with_insertion(0.3), with_insertion(0.7, 40), Factorization::automatic});
  for (const Family& f : families) {
    INFO(f.name);
    runtime::SolverOptions options;
    options.factorization = f.mode;
    runtime::SetupCache cache;
    for (const ir::Model* m : {&f.first, &f.second, &f.first}) {
      const auto which = m->cases.empty() ? std::nullopt : kFirst;
      const runtime::CaseResult fresh = runtime::solve_case(*m, which, options);
      const runtime::CaseResult kept = runtime::solve_case(*m, which, options, &cache);
      REQUIRE(fresh.report.converged());
      require_identical(fresh, kept);
    }
    CHECK(cache.built() == 1);
    CHECK(cache.reused() == 2);
  }
}

TEST_CASE("threads asking for set-ups at once: each shape built once, the same one handed out",
          "[runtime][setup][threads]") {
  // Four threads ask for three shapes (chains of 20, 21, 22 nodes) in turn, 12 times each:
  // 3 builds, every other ask reused, and every ask of a shape gets the one set-up (an asker
  // that comes while it is being built waits for it instead of building it again).
  std::vector<runtime::Model> models;
  for (int n : {20, 21, 22}) models.push_back(runtime::lower(gen::chain(n), std::nullopt));
  runtime::SetupCache cache;
  constexpr int kThreads = 4, kAsks = 12;
  std::vector<std::vector<const runtime::NewtonSetup*>> got(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < kAsks; ++k)
        got[t].push_back(cache.setup(models[(t + k) % 3], Factorization::automatic).get());
    });
  for (std::thread& t : threads) t.join();
  CHECK(cache.built() == 3);
  CHECK(cache.reused() == kThreads * kAsks - 3);
  CHECK(cache.shapes() == 3);
  for (int t = 0; t < kThreads; ++t)  // thread 0's ask k was of shape k % 3
    for (int k = 0; k < kAsks; ++k)
      CHECK(got[t][static_cast<size_t>(k)] == got[0][static_cast<size_t>((t + k) % 3)]);
}

TEST_CASE("a set-up copied into a solver on the supernodal backend factorises as its own",
          "[runtime][setup]") {
  const runtime::Model model = runtime::lower(gen::mesh(9, 9), kFirst);
  runtime::SolverOptions options;
  options.factorization = Factorization::supernodal;
  const auto setup = runtime::build_setup(model, options.factorization);
  runtime::NewtonSolver own(model, options), shared_a(model, options, setup),
      shared_b(model, options, setup);
  for (int k = 0; k < 3; ++k) {
    own.iterate();
    shared_a.iterate();
    shared_b.iterate();
    CHECK(own.workspace().q == shared_a.workspace().q);
    CHECK(own.workspace().q == shared_b.workspace().q);
  }
}

TEST_CASE("the kept solver reads the loads again: a load set to zero leaves a node unloaded",
          "[runtime][setup][kept]") {
  // G - B, one tendon at its rest length pulled by 1 N at B, beside a loaded V-cable H1 - C -
  // H2; with B's load gone GB falls slack and B carries nothing (S7004), which the warm solve
  // must say without a cold retry (a stale "B is loaded" made it a mechanism: B's pivots are
  // zero against the cable's).
  Builder b;
  const auto g = b.ground("G", {0, 0, 0});
  const auto n = b.node("B", {10, 0, 0});
  b.tendon("GB", {g, n}, 785, 10);
  b.load(n, {1, 0, 0});
  const auto h1 = b.ground("H1", {-40, 30, 50}), h2 = b.ground("H2", {40, 30, 50});
  const auto c = b.node("C", {0, 0, 50});
  b.tendon("H1C", {h1, c}, 785, 49.5);
  b.tendon("H2C", {h2, c}, 785, 49.5);
  b.load(c, {0, -10, 0});
  runtime::KeptSolver kept(b.m, kFirst, {});
  REQUIRE(kept.solve().report.converged());  // cold: the warm solver is made after it
  kept.model().load(0, 1) = 2;
  REQUIRE(kept.solve().report.converged());  // warm: its solver read "B is loaded"
  REQUIRE(kept.cold_solves() == 1);
  kept.model().load.col(1).setZero();
  const runtime::CaseResult r = kept.solve();
  REQUIRE(r.report.converged());
  CHECK(r.report.unloaded == std::vector<ir::NodeId>{n});
  CHECK(r.report.strategy == "newton (warm)");
  CHECK(kept.warm_solves() == 2);  // before the fix: a false mechanism, then a cold solve
  CHECK(kept.cold_solves() == 1);
}

TEST_CASE("the kept solver from the start geometry computes what a new solver does",
          "[runtime][setup][kept]") {
  const ir::Model m = gen::tree(5);
  runtime::KeptSolver kept(m, kFirst, {});
  REQUIRE(kept.solve(false).report.converged());
  for (double scale : {2.0, 0.5, 3.0}) {
    kept.model().load = scale * kept.lowered().load;
    const runtime::CaseResult again = kept.solve(false);
    runtime::Model fresh_model = kept.model();
    runtime::NewtonSolver fresh(fresh_model, {});
    const runtime::SolveReport report = fresh.run();
    REQUIRE(report.converged());
    CHECK(again.report.iterations == report.iterations);
    CHECK(again.report.residual == report.residual);
    const runtime::Workspace& ws = fresh.workspace();
    for (size_t e = 0; e < again.elements.size(); ++e)
      CHECK(again.elements[e].tension == ws.tension[e]);
  }
  CHECK(kept.cold_solves() == 1);
}

TEST_CASE("a kept solver refuses a rebase onto another shape", "[runtime][setup][kept]") {
  const ir::Model at = with_insertion(0.3), moved = with_insertion(0.6), end = with_insertion(0);
  runtime::KeptSolver kept(at, kFirst, {});
  CHECK(kept.rebase(moved));
  CHECK_FALSE(kept.rebase(end));  // weight 0 changes the pattern: refused, not mis-assembled
}

}  // namespace sinew::test
