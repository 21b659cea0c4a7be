// The kept Solver against fresh compiles: every changed input gives the answer a new compile
// with the same numbers gives, warm-started, and its mistakes are sinew::Error.
#include <catch2/catch.hpp>
#include <random>

#include "sinew/sinew.hpp"
#include "test/api/junction.hpp"

namespace {

std::shared_ptr<const sinew::Model> junction(
    const std::map<std::string, std::string>& params = {}) {
  sinew::CompileOptions options;
  options.params = params;
  sinew::Compilation c = sinew::compile_string(kJunction, "junction.sinew", options);
  REQUIRE(c);
  return c.model;
}

void same_tensions(const sinew::Result& a, const sinew::Result& b, double margin) {
  REQUIRE(a.elements.size() == b.elements.size());
  for (size_t e = 0; e < a.elements.size(); ++e) {
    INFO(a.elements[e].name);
    CHECK(a.elements[e].tension == Approx(b.elements[e].tension).margin(margin));
  }
  for (size_t i = 0; i < a.nodes.size(); ++i)
    for (int k = 0; k < 3; ++k)
      CHECK(a.nodes[i].position[static_cast<size_t>(k)] ==
            Approx(b.nodes[i].position[static_cast<size_t>(k)]).margin(1e-6));
}

}  // namespace

TEST_CASE("api solver: 200 changed forces agree with fresh compiles, warm-started") {
  auto model = junction();
  sinew::Solver solver(model);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> force(0.5, 200);
  for (int k = 0; k < 200; ++k) {
    const double f = force(rng);
    solver.set_force("EC", f);
    sinew::Result kept = solver.solve();
    REQUIRE(kept.converged);
    CHECK(kept.report.checked);
    if (k % 20 == 0) {
      sinew::Result fresh = junction({{"F", std::to_string(f) + "N"}})->solve();
      REQUIRE(fresh.converged);
      same_tensions(kept, fresh, 1e-7 * f);
    }
    CHECK(kept.tension("EC") == Approx(f).epsilon(1e-12));
  }
  CHECK(solver.warm_solves() >= 190);  // the first solve is cold
}

TEST_CASE("api solver: loads, rest lengths, moduli and grounded positions") {
  auto model = junction();
  sinew::Solver solver(model);
  solver.set_modulus("CS", 2000);
  sinew::Result a = solver.solve();
  sinew::Result a_fresh = junction({{"E_slip", "2GPa"}})->solve();
  REQUIRE(a.converged);
  same_tensions(a, a_fresh, 1e-7);

  solver.reset();
  sinew::Result back = solver.solve();
  same_tensions(back, model->solve(), 1e-7);

  solver.set_load("A", {0, 5, 0});
  solver.set_rest_length("LR", 31);
  solver.set_position("C", {31, 0, 0});
  sinew::Result moved = solver.solve();
  REQUIRE(moved.converged);
  CHECK(moved.report.checked);
  // Equilibrium at A from the returned values: the four strands and the load balance.
  const auto& pa = moved.node("A").position;
  double sum[3] = {0, 5, 0};
  const std::map<std::string, std::string> far{{"LR", "R"}, {"LU", "U"}, {"CS", "C"}, {"EC", "O"}};
  for (const auto& [element, node] : far) {
    const auto& pb = moved.node(node).position;
    double d[3] = {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int k = 0; k < 3; ++k) sum[k] += moved.tension(element) * d[k] / len;
  }
  for (double s : sum) CHECK(std::abs(s) < 1e-6);
  CHECK(moved.node("C").position[0] == 31);
  CHECK(moved.element("LR").rest_length == 31);
}

TEST_CASE("api solver: set_param recompiles, keeps the set-up and the other changes") {
  auto model = junction();
  sinew::Solver solver(model);
  solver.set_load("A", {0, 2, 0});
  solver.set_param("E_slip", "3GPa");
  sinew::Result r = solver.solve();
  sinew::Solver other(junction({{"E_slip", "3GPa"}}));
  other.set_load("A", {0, 2, 0});
  same_tensions(r, other.solve(), 1e-7);
  CHECK_THROWS_AS(solver.set_param("E_slip", "3mm"), sinew::Error);  // does not compile
  CHECK_THROWS_AS(solver.set_param("nope", "3"), sinew::Error);
  same_tensions(solver.solve(), r, 1e-7);  // unchanged by the failed calls
}

TEST_CASE("api solver: mistakes are sinew::Error naming the entity") {
  sinew::Solver solver(junction());
  auto message = [&](auto&& call) {
    try {
      call();
    } catch (const sinew::Error& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  CHECK(message([&] { solver.set_force("EX", 1); }).find("did you mean `EC`") != std::string::npos);
  CHECK(message([&] { solver.set_force("CS", 1); }).find("force_source") != std::string::npos);
  CHECK(message([&] {
          solver.set_position("A", {0, 0, 0});
        }).find("grounded") != std::string::npos);
  CHECK_THROWS_AS(solver.set_load("A", {NAN, 0, 0}), sinew::Error);
  CHECK_THROWS_AS(solver.set_rest_length("CS", -1), sinew::Error);
  CHECK_THROWS_AS(sinew::Solver(nullptr), sinew::Error);
  sinew::Result r = solver.solve();  // still usable
  CHECK(r.converged);
}

TEST_CASE("api solver: a far equilibrium is found, then the compiled one again") {
  sinew::Solver solver(junction());
  REQUIRE(solver.solve().converged);
  solver.set_load("A", {1e3, 0, 0});  // A is pushed past C: CS pulls it back from there
  sinew::Result far = solver.solve();
  REQUIRE(far.converged);
  CHECK(far.report.checked);
  CHECK(far.node("A").position[0] > 30);
  CHECK(far.tension("CS") > 100);
  solver.reset();
  sinew::Result back = solver.solve();
  REQUIRE(back.converged);
  CHECK(back.tension("CS") == Approx(11.08).margin(0.02));
}

TEST_CASE("api solver: a change no equilibrium survives is an S7001, then recovers") {
  // C is attached to nothing: unloaded it is merely undetermined (S7004); loaded, nothing
  // can hold it.
  const std::string text =
      "A = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1\nC = JOINT 20 0 0 1\n"
      "T = TENDON A B 10 mm 1 GPa 0.5 mm\ncase c { load B (1, 0, 0) N }\n";
  sinew::Compilation c = sinew::compile_string(text, "lost.sinew");
  REQUIRE(c);
  sinew::Solver solver(c.model);
  REQUIRE(solver.solve().converged);
  solver.set_load("C", {0, 1, 0});
  sinew::Result lost = solver.solve();
  REQUIRE_FALSE(lost.converged);
  CHECK(lost.report.status != "converged");
  REQUIRE(lost.diagnostics.has_errors());
  CHECK(lost.diagnostics.all().front().code == "S7001");
  REQUIRE(lost.diagnostics.all().front().location);
  CHECK(lost.diagnostics.all().front().location->line == 3);  // C's statement
  CHECK(lost.report.attempts.size() >= 3);  // the warm try failed: the whole ladder ran
  solver.reset();
  sinew::Result back = solver.solve();
  REQUIRE(back.converged);
  CHECK(back.tension("T") == Approx(1).epsilon(1e-9));
}

TEST_CASE("api solver: joint_mechanics = false leaves moment arms out, nothing else") {
  sinew::Compilation c =
      sinew::compile_file(std::string(SINEW_SOURCE_DIR) + "/studies/extensor/finger.sinew");
  REQUIRE(c);
  sinew::SolveOptions with, without;
  with.case_name = without.case_name = "I";
  without.joint_mechanics = false;
  sinew::Solver a(c.model, with), b(c.model, without);
  for (double f : {20.0, 24.0}) {
    a.set_force("EC", f);
    b.set_force("EC", f);
    const sinew::Result ra = a.solve(), rb = b.solve();
    REQUIRE(ra.converged);
    REQUIRE(rb.converged);
    CHECK_FALSE(ra.moment_arms.empty());
    CHECK(rb.moment_arms.empty());
    CHECK(rb.joint_torques.empty());
    REQUIRE(ra.elements.size() == rb.elements.size());
    for (size_t e = 0; e < ra.elements.size(); ++e)
      CHECK(ra.elements[e].tension == rb.elements[e].tension);
    CHECK(ra.diagnostics.text() == rb.diagnostics.text());
  }
  CHECK(c.model->solve(without).moment_arms.empty());
}
