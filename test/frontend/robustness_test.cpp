// Mistakes that crashed sinew or reached ir::verify as an internal error (E0009), from the
// mutation campaign of issue 14: each must be a user diagnostic with its own code, and what
// compiles must pass ir::verify.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "ir/verify.hpp"
#include "test/frontend/helpers.hpp"

using sinew::test::compile_text;
using sinew::test::Compiled;
using namespace sinew;

namespace {
/// Compiles `text`, runs ir::verify on what compiled, and returns the codes.
Compiled& check(Compiled& c, const std::string& text) {
  compile_text(c, text);
  if (c.model) ir::verify(*c.model, c.diags);
  return c;
}

std::string sum_of_ones(int terms) {
  std::string s = "let x = 1";
  for (int i = 1; i < terms; ++i) s += "+1";
  return s + "\n";
}
}  // namespace

TEST_CASE("an error in a JOINT with contact= is reported, not a crash") {
  const char* sphere = "Y = SPHERE (0, 0, 0) 2\n";
  const std::pair<const char*, const char*> cases[] = {
      {"G = JOINT 1 2 3 contact=Y\n", "E0203"},            // the radius is missing
      {"G = JOINT 1 2 3 1 contact=Yy\n", "E0302"},         // a typo in the surface
      {"G = JOINT 1 2 3 -1 contact=Y\n", "E0206"},         // a negative radius
      {"G = JOINT 1 2 3 1 N contact=Y\n", "E0301"},        // a wrong unit
      {"G = JOINT 1 2 3 1 /HINGEE contact=Y\n", "E0207"},  // a typo in a flag
  };
  for (const auto& [joint, code] : cases) {
    Compiled c;
    check(c, std::string(sphere) + joint);
    INFO(joint << c.text());
    CHECK_FALSE(c.model);
    CHECK(c.has(code));
    CHECK_FALSE(c.has("E0009"));
  }
}

TEST_CASE("a joint defined twice with contact= gives its contact to no other node") {
  Compiled c;
  check(c,
        "Y = SPHERE (0, 0, 0) 2\nG = JOINT 1 2 3 1\nG = JOINT 1 2 3 1 contact=Y\n"
        "H = JOINT 5 0 0 1\n");
  INFO(c.text());
  CHECK(c.has("E0202"));
  CHECK_FALSE(c.has("E0009"));
}

TEST_CASE("an insertion whose joint has an error does not crash the bone's resolution") {
  Compiled c;
  check(c,
        "A = JOINT 0 0 0 1\nB = JOINT 10 0 0 1\nAB = BONE A B 10 1e9 1\n"
        "I = JOINT bone=AB t=0.5 /NOPE\n");
  INFO(c.text());
  CHECK(c.has("E0207"));
  CHECK_FALSE(c.has("E0009"));
}

TEST_CASE("user mistakes that verify used to catch as E0009 are user errors") {
  const std::string joints = "A = JOINT 0 0 0 1\nB = JOINT 10 0 0 1\nC = JOINT 5 5 0 1\n";
  const std::pair<std::string, const char*> cases[] = {
      {"Y = CYLINDER 1 anchor=(A, A)\n", "E0205"},
      {"T = TENDON A B 10 1e9 0.5\nI = JOINT bone=T t=0.5\n", "E0304"},
      {"T = TENDON A B 10 1e9 0.5\nY = CYLINDER 1 bone=T\n", "E0304"},
      {"S = SPHERE (5, 1, 0) 1\nT = TENDON A B 10 1e9 0.5 wrap=over(S, 99, 1)\n", "E0313"},
      {"S = SPHERE (5, 1, 0) 1\nT = TENDON A B 10 1e9 0.5 wrap=over(S, -1, 1)\n", "E0313"},
      {"T = TENDON A B 10 1e9 1e-200\n", "E0204"},
      {"T = TENDON A B 10 1e9 1e200\n", "E0204"},
      {"T = TENDON A B 10 1e300 1e10\n", "E0204"},
      {"AB = BONE A B 10 1e9 1\nI = JOINT bone=AB t=0.5\nBI = BONE B I 5 1e9 1\n"
       "I2 = JOINT bone=BI t=0.5\nX = JOINT bone=AB t=0\n",
       nullptr},  // control: valid insertions
  };
  for (const auto& [text, code] : cases) {
    Compiled c;
    check(c, joints + text);
    INFO(text << c.text());
    CHECK_FALSE(c.has("E0009"));
    if (code) {
      CHECK(c.has(code));
      CHECK_FALSE(c.model);
    } else {
      CHECK(c.model);
    }
  }
}

TEST_CASE("an insertion on its own bone is an error") {
  Compiled c;
  check(c, "A = JOINT 0 0 0 1\nAB = BONE A I 10 1e9 1\nI = JOINT bone=AB t=0.5\n");
  INFO(c.text());
  CHECK(c.has("E0205"));
  CHECK_FALSE(c.has("E0009"));
}

TEST_CASE("axes and normals of extreme magnitude are normalised exactly") {
  Compiled c;
  check(c,
        "A = JOINT 0 0 0 1 /HINGE axis=(1e-300, 0, 0)\n"
        "B = JOINT 1 0 0 1 /SLIDER axis=(1e200, 1e200, 0)\n"
        "C = JOINT 2 0 0 1 /HINGE axis=(5e-324, 0, -5e-324)\n"
        "Y = CYLINDER (0, 0, 0) (0, 1e-310, 0) 1\n");
  INFO(c.text());
  REQUIRE(c.model);
  CHECK_FALSE(c.has("E0009"));
  CHECK(c.model->nodes[0].axis[0] == 1.0);
  CHECK(c.model->nodes[1].axis[0] == Approx(std::sqrt(0.5)));
  CHECK(c.model->nodes[1].axis[1] == Approx(std::sqrt(0.5)));
  CHECK(c.model->nodes[2].axis[2] == Approx(-std::sqrt(0.5)));
  CHECK(c.model->surfaces[0].axis[1] == 1.0);
}

TEST_CASE("a mirror normal of 1e200 is a plane, not an internal error") {
  Compiled c;
  check(c,
        "submodel Side(A) {\n  K = JOINT 10 5 3 1\n  T = TENDON A K 5 1e9 0.5\n}\n"
        "O = JOINT 0 0 0 1 /GROUNDED\nradial = Side O\n"
        "ulnar = MIRROR radial normal=(0, 0, 1e200)\n");
  INFO(c.text());
  REQUIRE(c.model);
  CHECK_FALSE(c.has("E0009"));
  auto k = c.model->find_node("ulnar.K");
  REQUIRE(k);
  CHECK(c.model->node(*k).position[2] == Approx(-3));
}

TEST_CASE("a long sum is an error with a caret, not a stack overflow") {
  for (int terms : {6000, 100000}) {
    Compiled c;
    check(c, sum_of_ones(terms) + "A = JOINT x 0 0 1\n");
    INFO(terms);
    CHECK(c.has("E0100"));
    CHECK_FALSE(c.has("E0009"));
    CHECK(c.text().find("more than 256 operators") != std::string::npos);
  }
}

TEST_CASE("a sum at the operator limit compiles") {
  Compiled c;
  check(c, sum_of_ones(257) + "A = JOINT x 0 0 1\n");  // 256 operators
  INFO(c.text());
  REQUIRE(c.model);
  CHECK(c.model->nodes[0].position[0] == Approx(257));
}

TEST_CASE("65,500 nested blocks are one error, not a stack overflow") {
  const int depth = 65500;
  std::string text;
  text.reserve(static_cast<size_t>(depth) * 12);
  for (int i = 0; i < depth; ++i) text += "if true {\n";
  text += "A = JOINT 0 0 0 1\n";
  for (int i = 0; i < depth; ++i) text += "}\n";
  Compiled c;
  check(c, text);
  INFO(c.text().substr(0, 2000));
  CHECK(c.codes() == std::vector<std::string>{"E0100"});
}

TEST_CASE("a 4,000-deep submodel chain is an expansion-limit error") {
  const int depth = 4000;
  std::string text;
  for (int i = 0; i < depth; ++i)
    text += "submodel S" + std::to_string(i) + "(A) {\n  x = S" + std::to_string(i + 1) + " A\n}\n";
  text += "submodel S" + std::to_string(depth) + "(A) {\n  K = JOINT 1 0 0 1\n}\n";
  text += "O = JOINT 0 0 0 1\nroot = S0 O\n";
  Compiled c;
  check(c, text);
  CHECK(c.has("E0320"));
  CHECK_FALSE(c.has("E0009"));
  CHECK(c.text().find("nested more than 64 levels") != std::string::npos);
}

TEST_CASE("a 60-deep submodel chain compiles") {
  const int depth = 60;
  std::string text;
  for (int i = 0; i < depth; ++i)
    text += "submodel S" + std::to_string(i) + "(A) {\n  x = S" + std::to_string(i + 1) + " A\n}\n";
  text += "submodel S" + std::to_string(depth) + "(A) {\n  K = JOINT 1 0 0 1\n}\n";
  text += "O = JOINT 0 0 0 1\nroot = S0 O\n";
  Compiled c;
  check(c, text);
  INFO(c.text());
  CHECK(c.model);
}
