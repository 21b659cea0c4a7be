#include <catch2/catch.hpp>
#include <cmath>

#include "sinew/sinew.hpp"

TEST_CASE("api builder: a V cable to its closed form") {
  // Two strands from (-40, 0, 0) and (40, 0, 0) meet at J, 30 mm below the middle; 10 N down.
  // Each carries T = 10 / (2 cos(t)) with tan(t) = 40 / 30 at equilibrium (stiff strands).
  sinew::Builder b;
  b.node("L", {-40, 0, 0}, "grounded", 1)
      .node("R", {40, 0, 0}, "grounded", 1)
      .node("J", {0, -30, 0}, "free", 1)
      .strand("SL", {"L", "J"}, 0, 2e6, 0.5)
      .strand("SR", {"R", "J"}, 0, 2e6, 0.5)
      .load("J", {0, -10, 0});
  sinew::Compilation c = b.build();
  INFO(b.source() << c.diagnostics.text());
  REQUIRE(c);
  sinew::Result r = c.model->solve();
  REQUIRE(r.converged);
  const double expected = 10 / (2 * 0.6);
  CHECK(r.tension("SL") == Approx(expected).epsilon(1e-4));
  CHECK(r.tension("SR") == Approx(r.tension("SL")).epsilon(1e-9));
}

TEST_CASE("api builder: wraps, bones and insertions round-trip through the script") {
  sinew::Builder b;
  b.node("O", {0, 0, 0}, "grounded", 1)
      .node("T", {60, 0, 0}, "grounded", 1)
      .bone("BN", "O", "T")
      .insertion("I", "BN", 0.5)
      .node("A", {-10, -40, 0}, "grounded", 1)
      .node("C", {10, -40, 0}, "free", 1)
      .cylinder("P", {0, 0, 0}, {0, 0, 1}, 10)
      .strand("ROPE", {"A", "C"}, 150, 1000, 0.5, "tendon", {"P"})
      .load("C", {0, -20, 0});
  sinew::Compilation c = b.build();
  INFO(b.source() << c.diagnostics.text());
  REQUIRE(c);
  CHECK(c.model->elements().size() == 2);
  sinew::Result r = c.model->solve();
  REQUIRE(r.converged);
  CHECK(r.tension("ROPE") == Approx(20).epsilon(1e-6));
}

TEST_CASE("api builder: a mistake names the caller's entity") {
  sinew::Builder b;
  b.node("A", {0, 0, 0}, "grounded").strand("S", {"A", "Bx"}, 10, 1000, 0.5);
  sinew::Compilation c = b.build();
  INFO(b.source() << c.diagnostics.text());
  REQUIRE_FALSE(c);
  REQUIRE(c.diagnostics.has_errors());
  CHECK(c.diagnostics.all().front().message.find("Bx") != std::string::npos);
  CHECK_THROWS_AS(b.node("N", {NAN, 0, 0}), sinew::Error);
  CHECK_THROWS_AS(b.node("N", {0, 0, 0}, "floating"), sinew::Error);
  CHECK_THROWS_AS(b.strand("S2", {"A"}, 10, 1000, 0.5), sinew::Error);
}
