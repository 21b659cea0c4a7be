// Elaboration bounds (issue 14): a submodel tree that doubles at each level, mirrors of
// mirrors, wide loops. Each ends in E0320 with a caret (and the instance chain), after bounded
// work; the memory charged is checked against real peak RSS by test/mutation/memory_test.py.
#include <catch2/catch.hpp>
#include <string>

#include "test/frontend/helpers.hpp"

using sinew::test::compile_text;
using sinew::test::Compiled;
using namespace sinew;

namespace {
/// Submodel S0 instantiates S1 twice, ..., S<depth> holds a joint and a tendon.
std::string tree(int depth) {
  std::string s;
  for (int d = 0; d < depth; ++d)
    s += "submodel S" + std::to_string(d) + "(A) {\n  x = S" + std::to_string(d + 1) +
         " A\n  y = S" + std::to_string(d + 1) + " A\n}\n";
  s += "submodel S" + std::to_string(depth) +
       "(A) {\n  K = JOINT 1 2 3 1\n  T = TENDON A K 5 1e9 0.5\n}\n";
  return s + "G = JOINT 0 0 0 1 /GROUNDED\nroot = S0 G\n";
}

/// One loop making `n` joints and `n` tendons.
std::string wide_loop(int n) {
  return "G = JOINT 0 0 0 1 /GROUNDED\nfor i in 1.." + std::to_string(n) +
         " {\n  J[i] = JOINT i 0 0 1\n  T[i] = TENDON G J[i] 10 1e9 0.5\n}\n";
}

/// A submodel of `width` joints and tendons, mirrored `count` times, each image of the last.
std::string wide_mirrors(int width, int count) {
  std::string s = "P = JOINT 0 0 0 1 /GROUNDED\nsubmodel Side(A) {\n  for i in 1.." +
                  std::to_string(width) +
                  " {\n    K[i] = JOINT 20 8 i 0.5\n    T[i] = TENDON A K[i] 21 1e9 0.5\n  }\n}\n"
                  "m0 = Side P\n";
  for (int i = 1; i <= count; ++i)
    s += "m" + std::to_string(i) + " = MIRROR m" + std::to_string(i - 1) + " normal=(0, 0, 1)\n";
  return s;
}

/// Whether `c` stopped with the memory-limit E0320 (and only that error).
bool stopped_by_memory(const Compiled& c) {
  return !c.model && c.diags.error_count() == 1 && c.codes() == std::vector<std::string>{"E0320"} &&
         c.diags.diagnostics().front().message.find("MiB of entities") != std::string::npos;
}

std::string mirror_chain(int count) {
  std::string s =
      "P = JOINT 0 0 0 1 /GROUNDED\nsubmodel Side(A) {\n  K = JOINT 20 8 5 0.5\n"
      "  T = TENDON A K 21 1e9 0.5\n}\nm0 = Side P\n";
  for (int i = 1; i <= count; ++i)
    s += "m" + std::to_string(i) + " = MIRROR m" + std::to_string(i - 1) + " normal=(0, 0, 1)\n";
  return s;
}
}  // namespace

TEST_CASE("a submodel tree past the memory limit is E0320 with the instance chain") {
  frontend::CompileOptions opt;
  opt.memory_limit = size_t{4} << 20;  // 4 MiB: a tree of 2^20 leaves is far past it
  Compiled c;
  compile_text(c, tree(20), opt);
  INFO(c.text().substr(0, 2000));
  CHECK_FALSE(c.model);
  REQUIRE(c.diags.error_count() == 1);
  const support::Diagnostic& d = c.diags.diagnostics().front();
  CHECK(support::code_info(d.code).code == std::string("E0320"));
  CHECK(d.message.find("4 MiB of entities") != std::string::npos);
  size_t chain = 0;  // one note per instance level, outermost `root`
  for (const auto& child : d.children) chain += child.message.rfind("in instance `root", 0) == 0;
  CHECK(chain == 21);
}

TEST_CASE("a submodel tree under the memory limit compiles") {
  frontend::CompileOptions opt;
  opt.memory_limit = size_t{4} << 20;
  Compiled c;
  compile_text(c, tree(6), opt);  // 64 leaves
  INFO(c.text());
  REQUIRE(c.model);
  CHECK(c.model->nodes.size() == 1 + 64);
}

TEST_CASE("mirrors of mirrors deeper than 64 are one E0320") {
  Compiled c;
  compile_text(c, mirror_chain(2000));
  INFO(c.text().substr(0, 2000));
  CHECK_FALSE(c.model);
  CHECK(c.diags.error_count() == 1);
  CHECK(c.codes() == std::vector<std::string>{"E0320"});
  Compiled ok;
  compile_text(ok, mirror_chain(64));
  INFO(ok.text().substr(0, 2000));
  CHECK(ok.model);
}

TEST_CASE("each family of models compiles under the memory limit and stops past it") {
  frontend::CompileOptions opt;
  opt.memory_limit = size_t{4} << 20;  // 4 MiB: ~1 KiB per joint and tendon with its frames
  struct Family {
    const char* name;
    std::string under, past;
  };
  const Family families[] = {
      {"wide loop", wide_loop(500), wide_loop(40000)},
      {"submodel tree", tree(6), tree(16)},
      {"mirrors of mirrors", wide_mirrors(5, 60), wide_mirrors(2000, 60)},
  };
  for (const Family& f : families) {
    INFO(f.name);
    Compiled under;
    compile_text(under, f.under, opt);
    INFO(under.text().substr(0, 2000));
    CHECK(under.model);
    Compiled past;
    compile_text(past, f.past, opt);
    INFO(past.text().substr(0, 2000));
    CHECK(stopped_by_memory(past));
    CHECK(past.diags.diagnostics().front().primary());  // a location for the caret
  }
}

TEST_CASE("a loop past the memory limit points into the loop, its iteration a note") {
  frontend::CompileOptions opt;
  opt.memory_limit = size_t{1} << 20;
  Compiled c;
  compile_text(c, wide_loop(100000), opt);
  INFO(c.text().substr(0, 2000));
  REQUIRE(stopped_by_memory(c));
  const support::Diagnostic& d = c.diags.diagnostics().front();
  REQUIRE(d.primary());
  const support::Span at = d.primary()->span;
  CHECK(c.sm.file(at.file).line_col(at.begin).line >= 3);  // a statement of the body
  REQUIRE_FALSE(d.children.empty());
  CHECK(d.children.back().message.rfind("in loop `i = ", 0) == 0);  // frames come last
}

TEST_CASE("the entities of a submodel tree share their instance frames") {
  Compiled c;
  compile_text(c, tree(3));
  REQUIRE(c.model);
  const ir::Model& m = *c.model;
  auto frames = [&](std::string_view node) -> const ir::Frames& {
    return m.prov(m.node(*m.find_node(node)).prov).frames;
  };
  const ir::Frames& xxx = frames("root.x.x.x.K");
  REQUIRE(xxx.size() == 4);  // the leaf instance, its parent, grandparent, `root`
  CHECK(xxx.front().what == "in instance `root.x.x.x` of `S3`");
  CHECK(xxx.back().what == "in instance `root` of `S0`");
  // The tendon of the same leaf holds the very same links, its sibling leaf the outer ones.
  CHECK(m.prov(m.element(*m.find_element("root.x.x.x.T")).prov).frames.identity() ==
        xxx.identity());
  CHECK(frames("root.x.x.y.K").outer().identity() == xxx.outer().identity());
  CHECK(frames("root.y.x.x.K").outer().outer().outer().identity() ==
        xxx.outer().outer().outer().identity());
}
