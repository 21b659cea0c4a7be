// Dragging a node rewrites its literal, or the param it names, and refuses a computed one.
#include "studio/move.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "engine/pipeline.hpp"
#include "grammar/syntax.hpp"

namespace {

using sinew::studio::plan_move;

// The text after moving `node` to `to` (mm), or "refused: REASON".
std::string moved(const std::string& text, const std::string& node, sinew::ir::Vec3 to) {
  sinew::engine::Session session;
  auto file = session.sources().add("m.sinew", text);
  auto model = sinew::engine::compile_and_verify(file, {}, session);
  REQUIRE(model);
  sinew::syntax::File tree;
  REQUIRE(sinew::grammar::parse(file, session.sources(), session.diags(), tree));
  auto plan = plan_move(tree, *model, node, to);
  if (!plan.refusal.empty()) return "refused: " + plan.refusal;
  std::string out = text;
  for (auto it = plan.edits.rbegin(); it != plan.edits.rend(); ++it)  // written in text order
    out.replace(it->span.begin, it->span.end - it->span.begin, it->replacement);
  return out;
}

const std::string kPair =
    "A = JOINT (-30, 0, 0) mm 1 mm /GROUNDED\n"
    "B = JOINT 30 0 0 1 /GROUNDED\n"
    "AB = TENDON A B 59.9 mm 1 GPa 0.5 mm\n";

}  // namespace

TEST_CASE("move: the literals of the node's statement, in its units", "[studio]") {
  CHECK(moved(kPair, "A", {-12.5, 4.25, 0}) ==
        "A = JOINT (-12.5, 4.25, 0) mm 1 mm /GROUNDED\n"
        "B = JOINT 30 0 0 1 /GROUNDED\n"
        "AB = TENDON A B 59.9 mm 1 GPa 0.5 mm\n");
  CHECK(moved(kPair, "B", {31.00049, 0, -2}) ==
        "A = JOINT (-30, 0, 0) mm 1 mm /GROUNDED\n"
        "B = JOINT 31 0 -2 1 /GROUNDED\n"
        "AB = TENDON A B 59.9 mm 1 GPa 0.5 mm\n");
  // A coordinate in cm keeps its unit; 0.001 mm is the rounding.
  CHECK(moved("A = JOINT (1 cm, 0, 0) 1 /GROUNDED\n", "A", {12.3456, 0, 0}) ==
        "A = JOINT (1.2346 cm, 0, 0) 1 /GROUNDED\n");
}

TEST_CASE("move: a coordinate named by a param rewrites the param's default", "[studio]") {
  const std::string text =
      "param ax = -30 mm\n"
      "A = JOINT ax 0 0 1 /GROUNDED\n"
      "B = JOINT 30 0 0 1 /GROUNDED\n";
  CHECK(moved(text, "A", {-20, 0, 0}) ==
        "param ax = -20 mm\n"
        "A = JOINT ax 0 0 1 /GROUNDED\n"
        "B = JOINT 30 0 0 1 /GROUNDED\n");
}

TEST_CASE("move: a computed position is refused with its reason", "[studio]") {
  const std::string let = "let p = (1, 2, 3) mm\nA = JOINT p 1 mm /GROUNDED\n";
  CHECK(moved(let, "A", {0, 0, 0}).starts_with("refused: `A` cannot be moved in the text"));
  const std::string sum = "let d = 5 mm\nA = JOINT (d + 1 mm, 0 mm, 0 mm) 1 mm /GROUNDED\n";
  CHECK(moved(sum, "A", {7, 0, 0}).find("its x is computed") != std::string::npos);
  // ... but a drag that leaves the computed coordinate alone rewrites the literal ones.
  CHECK(moved(sum, "A", {6, 2, 0}) ==
        "let d = 5 mm\nA = JOINT (d + 1 mm, 2 mm, 0 mm) 1 mm /GROUNDED\n");
  const std::string loop = "for i in 1..2 { J[i] = JOINT (i, 0, 0) mm 1 mm /GROUNDED }\n";
  CHECK(moved(loop, "J[2]", {5, 0, 0}).find("made in loop `i = 2`") != std::string::npos);
  CHECK(moved(kPair, "Z", {0, 0, 0}).find("no such node") != std::string::npos);
}

TEST_CASE("move: a node of an instance or a mirror is refused", "[studio]") {
  const std::string text =
      "submodel Side(A) {\n  K = JOINT 20 8 5 0.5 /GROUNDED\n  S = TENDON A K 21 1e9 0.5\n}\n"
      "P = JOINT 0 0 0 1 /GROUNDED\n"
      "r = Side P\n"
      "u = MIRROR r normal=(0, 0, 1)\n";
  CHECK(moved(text, "r.K", {1, 2, 3}).find("in instance `r` of `Side`") != std::string::npos);
  CHECK(moved(text, "u.K", {1, 2, 3}).find("mirror of `r`") != std::string::npos);
  CHECK(moved(text, "P", {1, 0, 0}).find("\nP = JOINT 1 0 0 1 /GROUNDED\n") != std::string::npos);
}

TEST_CASE("a literal is written whole however long it is") {
  using sinew::studio::format_literal;
  CHECK(format_literal(12.5, 3) == "12.5");
  CHECK(format_literal(-0.0001, 3) == "0");
  const std::string huge = format_literal(1e300, 3);  // was cut at 63 bytes
  CHECK(huge.size() == 301);
  CHECK(huge.front() == '1');
  CHECK(std::stod(huge) == 1e300);
}
