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
  CHECK_THROWS_AS(b.node("N1", {NAN, 0, 0}), sinew::Error);
  CHECK_THROWS_AS(b.node("N1", {0, 0, 0}, "floating"), sinew::Error);
  CHECK_THROWS_AS(b.strand("S2", {"A"}, 10, 1000, 0.5), sinew::Error);
}

namespace {
/// The message of the sinew::Error that `call` throws ("" when it throws none).
template <class F>
std::string error_of(F&& call) {
  try {
    call();
  } catch (const sinew::Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("api builder: every name written into the script is checked at the call") {
  sinew::Builder b;
  b.node("L", {-40, 0, 0}, "grounded").node("J", {0, -30, 0});
  const std::string before = b.source();
  // The reviewer's injection: one call must not write a second, grounded node.
  CHECK(error_of([&] { b.node("Z = JOINT (0,0,0) mm 1 mm /GROUNDED\nQ", {1, 0, 0}); }) ==
        "node `Z = JOINT (0,0,0) mm 1 mm /GROUNDED\\nQ`: the name is not a name (a name is an "
        "ASCII letter or `_`, then letters, digits and `_`)");
  CHECK(error_of([&] { b.node("let", {1, 0, 0}); }) ==
        "node `let`: the name is a keyword of the language");
  CHECK(error_of([&] { b.node("mm", {1, 0, 0}); }) == "node `mm`: the name is a unit");
  CHECK(error_of([&] { b.node("JOINT", {1, 0, 0}); }).find("statement kind") !=
        std::string::npos);
  CHECK(error_of([&] { b.node("pi", {1, 0, 0}); }) ==
        "node `pi`: the name is a constant of the language");
  for (const std::string bad : {"case", "for", "true", "J[1]", "A%b", "a;b", "my node", ""}) {
    INFO(bad);
    CHECK_THROWS_AS(b.node(bad, {1, 0, 0}), sinew::Error);
    CHECK_THROWS_AS(b.hinge(bad, {1, 0, 0}, {0, 0, 1}), sinew::Error);
    CHECK_THROWS_AS(b.slider(bad, {1, 0, 0}, {1, 0, 0}), sinew::Error);
    CHECK_THROWS_AS(b.insertion(bad, "BN", 0.5), sinew::Error);
    CHECK_THROWS_AS(b.insertion("I", bad, 0.5), sinew::Error);
    CHECK_THROWS_AS(b.bone(bad, "L", "J"), sinew::Error);
    CHECK_THROWS_AS(b.bone("BN", "L", bad), sinew::Error);
    CHECK_THROWS_AS(b.strand(bad, {"L", "J"}, 0, 1000, 0.5), sinew::Error);
    CHECK_THROWS_AS(b.strand("S", {"L", bad}, 10, 1000, 0.5), sinew::Error);
    if (!bad.empty())  // "" is "no wrap on this segment"
      CHECK_THROWS_AS(b.strand("S", {"L", "J"}, 0, 1000, 0.5, "tendon", {bad}), sinew::Error);
    CHECK_THROWS_AS(b.muscle(bad, "L", "J", 10), sinew::Error);
    CHECK_THROWS_AS(b.muscle("M", bad, "J", 10), sinew::Error);
    CHECK_THROWS_AS(b.muscle("M", "L", bad, 10), sinew::Error);
    CHECK_THROWS_AS(b.sphere(bad, {0, 0, 0}, 5), sinew::Error);
    CHECK_THROWS_AS(b.cylinder(bad, {0, 0, 0}, {0, 0, 1}, 5), sinew::Error);
    CHECK_THROWS_AS(b.load(bad, {0, 1, 0}), sinew::Error);
  }
  CHECK(error_of([&] { b.strand("S", {"L", "J[1]"}, 10, 1000, 0.5); }) ==
        "strand `S`: its path's node `J[1]` is not a name (a name is an ASCII letter or `_`, "
        "then letters, digits and `_`)");
  CHECK(b.source() == before);  // nothing was written
}

TEST_CASE("api builder: a rest length is positive, or 0 for the start length, which must exist") {
  sinew::Builder b;
  b.node("L", {-40, 0, 0}, "grounded")
      .node("J", {0, -30, 0})
      .node("K", {-40, 0, 0})
      .bone("BN", "L", "J")
      .insertion("I", "BN", 0.5);
  CHECK(error_of([&] { b.strand("S", {"L", "J"}, -5, 1000, 0.5); }) ==
        "strand `S`: rest length -5 mm (give a positive length, or 0 for its start length)");
  CHECK_THROWS_AS(b.strand("S", {"L", "J"}, NAN, 1000, 0.5), sinew::Error);
  CHECK(error_of([&] { b.strand("S", {"L", "Q"}, 0, 1000, 0.5); }) ==
        "strand `S`: no start length to rest at: unknown node `Q`; add it with node(), hinge() "
        "or slider() first");
  CHECK(error_of([&] { b.strand("S", {"L", "j"}, 0, 1000, 0.5); }).find(
            "unknown node `j` (did you mean `J`?)") != std::string::npos);
  CHECK(error_of([&] { b.strand("S", {"L"}, 0, 1000, 0.5); }) ==
        "strand `S`: a path needs at least two nodes, got 1");
  CHECK(error_of([&] { b.strand("S", {"L", "K"}, 0, 1000, 0.5); }).find("zero length") !=
        std::string::npos);
  CHECK(error_of([&] { b.strand("S", {"L", "I"}, 0, 1000, 0.5); }).find("`I` is an insertion") !=
        std::string::npos);
  CHECK(error_of([&] { b.bone("B2", "L", "K"); }) ==
        "bone `B2`: its ends `L` and `K` coincide (a bone needs a length)");
  CHECK(error_of([&] { b.bone("B3", "L", "Q"); }).find("bone `B3`: unknown node `Q`") == 0);
  CHECK(b.source().find("S = ") == std::string::npos);
  b.strand("S", {"L", "J"}, 0, 1000, 0.5);  // 0: its start length, 50 mm
  CHECK(b.source().find("S = TENDON L J 50 mm") != std::string::npos);
}
