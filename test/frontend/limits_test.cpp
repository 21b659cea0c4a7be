// Elaboration bounds (issue 14): a submodel tree that doubles at each level, mirrors of
// mirrors. Each ends in E0320 with a caret (and the instance chain), after bounded work.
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
