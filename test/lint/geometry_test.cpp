// Rules about lengths, surfaces, stiffness and cases: W1004, W1005, W1007, W1008, W1014, W1015.
#include <catch2/catch.hpp>
#include <cmath>

#include "test/lint/model_builder.hpp"

using sinew::ir::NodeKind;
using sinew::lint::test::tripod;
using sinew::support::Code;

TEST_CASE("W1004: zero rest length") {
  auto b = tripod();
  b.m.elements[0].rest_length = 0;
  auto r = b.lint();
  INFO(r.codes());
  CHECK(r.count(Code::lint_zero_rest_length) == 1);
}

TEST_CASE("W1004: a rest length under 1% of the start length is near zero; 2% is not") {
  auto b = tripod();
  const auto& e = b.m.elements[0];
  const auto& p0 = b.m.node(e.path[0]).position;
  const auto& p1 = b.m.node(e.path[1]).position;
  const double start = std::hypot(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]);
  REQUIRE(start > 0);
  b.m.elements[0].rest_length = 0.009 * start;
  auto near = b.lint();
  INFO(near.codes());
  CHECK(near.count(Code::lint_zero_rest_length) == 1);
  b.m.elements[0].rest_length = 0.02 * start;
  CHECK(b.lint().count(Code::lint_zero_rest_length) == 0);
}

TEST_CASE("W1004: a force-source muscle may have rest length zero") {
  auto b = tripod();
  b.m.elements[0].rest_length = 0;
  b.m.elements[0].law.kind = sinew::ir::LawKind::force_source;
  b.m.elements[0].kind = sinew::ir::ElementKind::muscle;
  CHECK(b.lint().count(Code::lint_zero_rest_length) == 0);
}

TEST_CASE("W1005: longer than two grounded ends are apart") {
  auto b = tripod();
  b.tendon("GG", {*b.m.find_node("G1"), *b.m.find_node("G2")}, 20);
  auto r = b.lint();
  INFO(r.codes());
  CHECK(r.count(Code::lint_unreachable_rest_length) == 1);
  CHECK(r.count(Code::lint_grounded_strand) == 0);  // one report for one element
}

TEST_CASE("W1005: the bound follows bones from the ground") {
  auto b = tripod();
  auto g1 = *b.m.find_node("G1");
  auto g2 = *b.m.find_node("G2");
  auto tip = b.node("Tip", {0, 0, -5});
  b.bone("Bone", g1, tip);          // tip stays within 5 mm of G1
  b.tendon("Long", {g2, tip}, 30);  // G2 is 10 mm from G1: at most 15 mm
  b.tendon("Fine", {g2, tip}, 14);
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_unreachable_rest_length) == 1);
  CHECK(r.first(Code::lint_unreachable_rest_length)->message.find("`Long`") != std::string::npos);
}

TEST_CASE("W1005: a free end is unbounded") {
  auto b = tripod();
  b.m.elements[0].rest_length = 1000;
  CHECK(b.lint().count(Code::lint_unreachable_rest_length) == 0);
}

TEST_CASE("W1007: a node that starts inside a surface it contacts") {
  auto b = tripod();
  auto s = b.sphere("Head", {3, 3, 4}, 2);  // F = (3, 3, 5) is 1 mm from the centre
  b.m.nodes[b.m.find_node("F")->index()].contacts.push_back(s);
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_node_inside_surface) == 1);
  CHECK(r.first(Code::lint_node_inside_surface)->labels[0].text == "1 mm inside");
  CHECK(r.count(Code::lint_unused_surface) == 0);
}

TEST_CASE("W1007: outside the surface is fine, and a wrapped sphere counts as used") {
  auto b = tripod();
  auto s = b.sphere("Head", {1, 0, 0}, 2);  // G1 = origin is inside, F is not
  b.m.elements[0].wraps.push_back({0, s, 0});
  auto r = b.lint();
  INFO(r.codes());
  CHECK(r.count(Code::lint_node_inside_surface) == 1);
  b.m.surfaces[0].center = {50, 50, 50};
  r = b.lint();
  CHECK(r.count(Code::lint_node_inside_surface) == 0);
  CHECK(r.count(Code::lint_unused_surface) == 0);
}

TEST_CASE("W1008: a surface nothing uses") {
  auto b = tripod();
  b.sphere("Spare", {50, 0, 0}, 1);
  CHECK(b.lint().count(Code::lint_unused_surface) == 1);
}

TEST_CASE("W1014: a stiffness orders of magnitude off its neighbours'") {
  auto b = tripod();
  auto g4 = b.ground("G4", {10, 10, 0});
  b.tendon("Slip", {g4, *b.m.find_node("F")});
  b.m.elements.back().law.ea *= 1e6;  // modulus given in Pa where MPa was meant
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_stiffness_outlier) == 1);
  CHECK(r.first(Code::lint_stiffness_outlier)->message.find("`Slip`") != std::string::npos);
  CHECK(r.first(Code::lint_stiffness_outlier)->message.find("stiffer") != std::string::npos);
}

TEST_CASE("W1014: a factor of ten is normal variation, and bones are not compared with strands") {
  auto b = tripod();
  b.m.elements[0].law.ea *= 10;
  auto g4 = b.ground("G4", {10, 10, 0});
  b.bone("Stiff", g4, *b.m.find_node("F"));
  b.m.elements.back().law.ea = 1e9;
  auto r = b.lint();
  INFO(r.codes());
  CHECK(r.count(Code::lint_stiffness_outlier) == 0);
}

TEST_CASE("W1015: a load case that loads nothing") {
  auto b = tripod();
  b.load_case("idle");
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_empty_case) == 1);
  CHECK(r.first(Code::lint_empty_case)->message.find("`idle`") != std::string::npos);
}

TEST_CASE("W1015: a load on a grounded node loads nothing; a muscle force does") {
  auto b = tripod();
  b.load_case("ground");
  b.point_load("ground", *b.m.find_node("G1"), {0, 0, 5});
  auto& c = b.load_case("muscle");
  c.muscles.push_back({sinew::ir::ElementId(0), 12.0, std::nullopt, std::nullopt});
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_empty_case) == 1);
  CHECK(r.first(Code::lint_empty_case)->message.find("`ground`") != std::string::npos);
}
