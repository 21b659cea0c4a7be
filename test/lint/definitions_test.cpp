// Rules on what the frontend records: W1010-W1012 (unused definitions), W1013 (mirrors).
#include <catch2/catch.hpp>

#include "test/lint/model_builder.hpp"

using sinew::lint::test::tripod;
using sinew::support::Code;

TEST_CASE("W1010-W1012: unused param, submodel and variant; used ones are quiet") {
  auto b = tripod();
  b.m.params.push_back({"used_len", 10, "mm", b.line("param used_len = 10 mm")});
  b.m.params.push_back({"spare", 3, "mm", b.line("param spare = 3 mm")});
  b.m.params.back().used = false;
  b.m.submodels.push_back({"band", b.line("submodel band"), false});
  b.m.submodels.push_back({"hood", b.line("submodel hood"), true});
  b.m.variants.push_back({"topology", {"a", "b"}, "a", b.line("variant topology"), {}});
  b.m.variants.back().used = false;
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_unused_param) == 1);
  CHECK(r.first(Code::lint_unused_param)->message.find("`spare`") != std::string::npos);
  REQUIRE(r.count(Code::lint_unused_submodel) == 1);
  CHECK(r.first(Code::lint_unused_submodel)->message.find("`band`") != std::string::npos);
  CHECK(r.count(Code::lint_unused_variant) == 1);
}

namespace {

// The tripod plus a mirror image of F across the plane x = 20 (F' = (37, 3, 5)) held by the
// mirrored tendons to mirrored grounds.
sinew::lint::test::ModelBuilder mirrored() {
  auto b = tripod();
  auto g1 = b.ground("G1'", {40, 0, 0});
  auto g2 = b.ground("G2'", {30, 0, 0});
  auto g3 = b.ground("G3'", {40, 10, 0});
  auto f = b.node("F'", {37, 3, 5});
  auto t1 = b.tendon("T1'", {g1, f});
  b.tendon("T2'", {g2, f});
  b.tendon("T3'", {g3, f});
  sinew::ir::Mirror mir;
  mir.name = "right";
  mir.plane_point = {20, 0, 0};
  mir.plane_normal = {2, 0, 0};  // not unit: the lint normalises it
  mir.prov = b.line("mirror right");
  for (const char* n : {"G1", "G2", "G3", "F"})
    mir.nodes.push_back({*b.m.find_node(n), *b.m.find_node(std::string(n) + "'")});
  mir.elements.push_back({*b.m.find_element("T1"), t1});
  b.m.mirrors.push_back(mir);
  return b;
}

}  // namespace

TEST_CASE("W1013: a symmetric mirror is quiet") {
  auto r = mirrored().lint();
  INFO(r.codes());
  CHECK(r.count(Code::lint_asymmetric_mirror) == 0);
}

TEST_CASE("W1013: a moved image node and an edited image element are reported") {
  auto b = mirrored();
  b.m.nodes[b.m.find_node("F'")->index()].position[1] = 3.5;
  b.m.elements[b.m.find_element("T1'")->index()].radius = 0.7;
  auto r = b.lint();
  INFO(r.codes());
  REQUIRE(r.count(Code::lint_asymmetric_mirror) == 2);
  std::string all;
  for (const auto& d : r.diags) all += d.message + "\n";
  CHECK(all.find("node `F'` is not the mirror image of `F`: it is 0.5 mm") != std::string::npos);
  CHECK(all.find("its radius (0.5 mm vs 0.7 mm) differs") != std::string::npos);
}
