// Rules about how the network is connected: W1001, W1002, W1003, W1006, W1009.
#include <catch2/catch.hpp>

#include "test/lint/model_builder.hpp"

using sinew::ir::ElementKind;
using sinew::ir::NodeKind;
using sinew::lint::test::tripod;
using sinew::support::Code;

TEST_CASE("the tripod reference model is clean") {
  auto r = tripod().lint();
  INFO(r.codes());
  CHECK(r.diags.empty());
  CHECK(r.warnings == 0);
}

TEST_CASE("W1001: a node no element touches") {
  auto b = tripod();
  b.node("X", {50, 50, 50});
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_orphan_node) == 1);
  const auto* d = r.first(Code::lint_orphan_node);
  CHECK(d->message.find("`X`") != std::string::npos);
  REQUIRE(d->primary());
  CHECK(b.text().substr(d->primary()->span.begin, 1) == "X");
  CHECK(r.count(Code::lint_floating_part) == 0);  // a lone node is W1001's only
  CHECK(r.count(Code::lint_mechanism) == 0);
}

TEST_CASE("W1001: an insertion node is not orphaned") {
  auto b = tripod();
  auto g = b.ground("G4", {0, 0, 20});
  auto a = b.ground("G5", {10, 0, 20});
  auto bone = b.bone("B", g, a);
  auto ins = b.node("I", {5, 0, 20}, NodeKind::insertion);
  b.m.nodes[ins.index()].bone = bone;
  b.m.nodes[ins.index()].t = 0.5;
  CHECK(b.lint().count(Code::lint_orphan_node) == 0);
}

TEST_CASE("W1002: a part connected to no grounded node") {
  auto b = tripod();
  auto p = b.node("P", {20, 0, 0});
  auto q = b.node("Q", {25, 0, 0});
  b.tendon("PQ", {p, q});
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_floating_part) == 1);
  CHECK(r.first(Code::lint_floating_part)->message.find("nothing loads it") != std::string::npos);
  CHECK(r.count(Code::lint_mechanism) == 0);  // floating parts are not rank-checked
}

TEST_CASE("W1002: a loaded floating part is still reported, as loaded") {
  auto b = tripod();
  auto p = b.node("P", {20, 0, 0});
  auto q = b.node("Q", {25, 0, 0});
  b.tendon("PQ", {p, q});
  b.point_load("pull", p, {1, 0, 0});
  auto r = b.lint();
  REQUIRE(r.count(Code::lint_floating_part) == 1);
  CHECK(r.first(Code::lint_floating_part)->message.find("is loaded") != std::string::npos);
}

TEST_CASE("W1003: a free node held by one strand, unless loaded") {
  auto b = tripod();
  auto f = *b.m.find_node("F");
  auto s = b.node("S", {3, 3, 15});
  b.tendon("FS", {f, s});
  auto r = b.lint();
  INFO(r.codes());
  CHECK(r.count(Code::lint_single_strand_node) == 1);
  CHECK(r.first(Code::lint_single_strand_node)->labels.size() == 2);  // node and its strand

  b.point_load("pull", s, {0, 0, 5});
  CHECK(b.lint().count(Code::lint_single_strand_node) == 0);
}

TEST_CASE("W1006: a strand with both ends grounded") {
  auto b = tripod();
  b.tendon("GG", {*b.m.find_node("G1"), *b.m.find_node("G2")});  // rest 9.9 of 10 mm: taut
  auto r = b.lint();
  INFO(r.codes());
  CHECK(r.count(Code::lint_grounded_strand) == 1);
  CHECK(r.count(Code::lint_unreachable_rest_length) == 0);
}

TEST_CASE("W1006: one grounded end is fine") {
  auto r = tripod().lint();
  CHECK(r.count(Code::lint_grounded_strand) == 0);
}

TEST_CASE("W1009: duplicate elements, in either direction") {
  auto b = tripod();
  b.tendon("T1b", {*b.m.find_node("F"), *b.m.find_node("G1")});
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_duplicate_element) == 1);
  const auto* d = r.first(Code::lint_duplicate_element);
  CHECK(d->message.find("`T1b` duplicates `T1`") != std::string::npos);
  CHECK(d->labels.size() == 2);
}

TEST_CASE("W1009: same path but another kind is not a duplicate") {
  auto b = tripod();
  b.element("L1", ElementKind::ligament, {*b.m.find_node("G1"), *b.m.find_node("F")});
  CHECK(b.lint().count(Code::lint_duplicate_element) == 0);
}
