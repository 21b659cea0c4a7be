// W1016: the rank check of the linearised equilibrium system, per node and per part.
#include <catch2/catch.hpp>

#include "test/lint/model_builder.hpp"

using sinew::ir::NodeKind;
using sinew::lint::test::ModelBuilder;
using sinew::lint::test::tripod;
using sinew::support::Code;

TEST_CASE("W1016: a node held by two strands can swing out of their plane") {
  ModelBuilder b;
  auto g1 = b.ground("G1", {0, 0, 0});
  auto g2 = b.ground("G2", {10, 0, 0});
  b.ground("G3", {0, 0, 7});  // keeps the model out of one plane
  b.tendon("T3", {*b.m.find_node("G3"), g1});
  auto f = b.node("F", {5, 5, 0});
  b.tendon("T1", {g1, f});
  b.tendon("T2", {g2, f});
  b.load_case("pull");
  b.point_load("pull", f, {0, 1, 0});
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_mechanism) == 1);
  const auto* d = r.first(Code::lint_mechanism);
  CHECK(d->message.find("node `F` is a mechanism: it can move along (0, 0, 1)") !=
        std::string::npos);
}

TEST_CASE("W1016: three strands in general position hold a node") {
  CHECK(tripod().lint().count(Code::lint_mechanism) == 0);
}

TEST_CASE("W1016: a planar network is checked in its plane only") {
  ModelBuilder b;
  auto g1 = b.ground("G1", {0, 0, 0});
  auto g2 = b.ground("G2", {10, 0, 0});
  auto f = b.node("F", {5, 5, 0});
  b.tendon("T1", {g1, f});
  b.tendon("T2", {g2, f});
  CHECK(b.lint().count(Code::lint_mechanism) == 0);
  // On the line between the grounds it can move across the line, in the plane.
  b.m.nodes[f.index()].position = {5, 0, 0};
  b.ground("G3", {0, 5, 0});  // keeps the plane z = 0 defined
  b.tendon("T3", {*b.m.find_node("G3"), g1});
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_mechanism) == 1);
  CHECK(r.first(Code::lint_mechanism)->message.find("along (0, 1, 0)") != std::string::npos);
}

TEST_CASE("W1016: a four-bar linkage sways: found by the part's rank, not by any node alone") {
  ModelBuilder b;
  auto g1 = b.ground("G1", {0, 0, 0});
  auto g2 = b.ground("G2", {10, 0, 0});
  auto a = b.node("A", {0, 5, 0});
  auto c = b.node("B", {10, 5, 0});
  b.bone("GA", g1, a);
  b.bone("AB", a, c);
  b.bone("BG", c, g2);
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_mechanism) == 1);
  const auto* d = r.first(Code::lint_mechanism);
  CHECK(d->message.find("part of a mechanism") != std::string::npos);
  CHECK(d->message.find("together with 1 other node ") != std::string::npos);
  CHECK((d->message.find("along (1, 0, 0)") != std::string::npos ||
         d->message.find("along (-1, 0, 0)") != std::string::npos));
  // A diagonal brace makes it rigid.
  b.bone("Brace", g1, c);
  CHECK(b.lint().count(Code::lint_mechanism) == 0);
}

TEST_CASE("W1016: a slider along its only strand is held; across it would not be") {
  ModelBuilder b;
  auto g = b.ground("G", {0, 0, 0});
  auto s = b.node("S", {10, 0, 0}, NodeKind::slider);
  b.m.nodes[s.index()].axis = {1, 0, 0};
  b.tendon("T", {g, s});
  b.load_case("pull");
  b.point_load("pull", s, {1, 0, 0});
  CHECK(b.lint().count(Code::lint_mechanism) == 0);
  b.m.nodes[s.index()].axis = {0, 1, 0};
  CHECK(b.lint().count(Code::lint_mechanism) == 1);
}

TEST_CASE("W1016: a force-source muscle gives no stiffness") {
  auto b = tripod();
  auto g4 = b.ground("G4", {3, 3, 20});
  auto& mus = b.m.elements[b.tendon("M", {g4, *b.m.find_node("F")}).index()];
  mus.kind = sinew::ir::ElementKind::muscle;
  mus.law.kind = sinew::ir::LawKind::force_source;
  CHECK(b.lint().count(Code::lint_mechanism) == 0);                    // the tripod still holds F
  b.m.elements.erase(b.m.elements.begin(), b.m.elements.begin() + 2);  // drop T1, T2
  auto r = b.lint();
  INFO(r.codes());
  CHECK(r.count(Code::lint_mechanism) == 1);  // T3 alone: F swings in a plane
}

// The node of the first test, F, on a ball below it: its contact holds it along the normal (0,
// 0, 1), the direction the two strands leave free.
namespace {
ModelBuilder two_strands_on_a_ball(bool anchored_on_free_node) {
  ModelBuilder b;
  auto g1 = b.ground("G1", {0, 0, 0});
  auto g2 = b.ground("G2", {10, 0, 0});
  b.ground("G3", {0, 0, 7});
  b.tendon("T3", {*b.m.find_node("G3"), g1});
  auto f = b.node("F", {5, 5, 0});
  b.tendon("T1", {g1, f});
  b.tendon("T2", {g2, f});
  auto ball = b.sphere("S", {5, 5, -3}, 2.5);
  b.m.nodes[f.index()].contacts.push_back(ball);
  if (anchored_on_free_node) {  // the ball's centre M is a node held in x and y only
    auto c = b.node("M", {5, 5, -3});
    b.tendon("TM1", {g1, c});
    b.tendon("TM2", {g2, c});
    b.m.surfaces[ball.index()].anchor_a = c;
  }
  return b;
}
}  // namespace

TEST_CASE("W1016: a contact holds its node along the surface normal") {
  auto r = two_strands_on_a_ball(false).lint();
  INFO(r.codes());
  CHECK(r.count(Code::lint_mechanism) == 0);
}

TEST_CASE("W1016: a node on a surface anchored to a loose node moves with it") {
  // M (the ball's centre) is free along the normal of its strands' plane, (0, 3, 5) / |.|, and
  // F rides on the ball: alone neither can move (F's contact row ties F's z to M's motion),
  // together they can: found by the part's rank, naming M (it moves most).
  auto r = two_strands_on_a_ball(true).lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_mechanism) == 1);
  const std::string& msg = r.first(Code::lint_mechanism)->message;
  CHECK(msg.find("node `M` is part of a mechanism: it can move along (0, 0.514, 0.857) together "
                 "with 1 other node") != std::string::npos);
}

TEST_CASE("W1016: a wrapped strand pulls its end toward the tangent point, not the other end") {
  // A rope from A over the top of a pulley (cylinder along z, radius 10 mm) down to C: C is
  // pulled up, toward the pulley's right edge (10, 0, 0), so it is held along y and free in x
  // and z (a pendulum). The straight chord A -> C runs along x and would say the opposite.
  ModelBuilder b;
  auto a = b.ground("A", {-10, -40, 0});
  b.ground("G", {0, 0, 30});  // G and H keep the model out of one plane
  b.ground("H", {0, 5, -30});
  auto c = b.node("C", {10, -40, 0});
  auto pulley = b.sphere("P", {0, 0, 0}, 10);
  b.m.surfaces[pulley.index()].kind = sinew::ir::SurfaceKind::cylinder;
  b.m.surfaces[pulley.index()].axis = {0, 0, 1};
  auto rope = b.tendon("ROPE", {a, c});
  b.m.elements[rope.index()].wraps.push_back({0, pulley, -1});
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_mechanism) == 1);
  CHECK(r.first(Code::lint_mechanism)->message.find("in the plane of (1, 0, 0) and (0, 0, 1)") !=
        std::string::npos);
}

TEST_CASE("W1016: a wrap over a surface anchored on a node moves with that node") {
  // The ball S rides on the node M, which its two strands leave free along z. The rope T from
  // G4 over S to F ties M to F: moving M alone along z changes T's length, so M alone is no
  // mechanism; M and F moving together are (F is held by T, T2, T3 only relative to M).
  ModelBuilder b;
  auto g1 = b.ground("G1", {-20, 0, 0});
  auto g2 = b.ground("G2", {20, 0, 0});
  auto g3 = b.ground("G3", {0, 0, 20});
  auto m = b.node("M", {0, 5, 0});
  b.tendon("M1", {g1, m});
  b.tendon("M2", {g2, m});
  auto ball = b.sphere("S", {0, 0, 0}, 3);
  b.m.surfaces[ball.index()].anchor_a = m;
  auto f = b.node("F", {0, 15, 0});
  auto t = b.tendon("T", {b.ground("G4", {0, -10, 6}), f});
  b.m.elements[t.index()].wraps.push_back({0, ball, 0});
  b.tendon("T2", {g1, f});
  b.tendon("T3", {g3, f});
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_mechanism) == 1);
  CHECK(r.first(Code::lint_mechanism)->message.find("together with 1 other node") !=
        std::string::npos);
}
