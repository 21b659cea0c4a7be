// grammar::name_problem: which strings a script writer (the API's Builder) may write as a
// plain name, checked against the grammar itself where it can be.
#include "grammar/names.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <regex>
#include <sstream>

#include "grammar/syntax.hpp"

using namespace sinew;

namespace {
/// Whether `name = JOINT 0 0 0 1` parses as a declaration of `name` (a plain name).
bool declares(const std::string& name) {
  support::SourceManager sm;
  support::DiagnosticEngine diags{sm};
  syntax::File file;
  auto id = sm.add("t.sinew", name + " = JOINT 0 0 0 1\n");
  if (!grammar::parse(id, sm, diags, file) || file.stmts.size() != 1) return false;
  const syntax::Stmt& s = file.stmts[0];
  return s.kind == syntax::StmtKind::decl && s.target &&
         s.target->kind == syntax::ExprKind::name && s.target->text == name;
}
}  // namespace

TEST_CASE("plain names pass") {
  for (const char* ok : {"A", "_", "_a1", "J12", "Joint2", "mm2", "Bone_", "pin", "lets", "N2",
                         "x"}) {
    INFO(ok);
    CHECK_FALSE(grammar::name_problem(ok));
    CHECK(declares(ok));
  }
}

TEST_CASE("strings that are not identifiers are refused") {
  for (const char* bad : {"", "1A", "my node", "J[1]", "A%b", "a;b", "radial.A", "a-b",
                          "Z = JOINT (0,0,0) mm 1 mm /GROUNDED\nQ", "J\xC3\xA9", "a\tb"}) {
    INFO(bad);
    auto why = grammar::name_problem(bad);
    REQUIRE(why);
    CHECK((why->find("not a name") != std::string::npos || *why == "is empty"));
  }
}

TEST_CASE("keywords, commands, units, kinds and constants are refused") {
  // Each keyword and command is one the grammar reads as such: a declaration of it does not
  // parse as the declaration of a name.
  for (const char* kw : {"let", "param", "for", "in", "if", "else", "variant", "submodel", "case",
                         "true", "false", "report", "mode", "force", "length", "activation",
                         "load", "import"}) {
    INFO(kw);
    CHECK(grammar::name_problem(kw) == "is a keyword of the language");
  }
  for (const char* unit : {"kN", "N", "mm", "cm", "m", "GPa", "MPa", "kPa", "Pa", "deg", "rad"}) {
    INFO(unit);
    CHECK(grammar::name_problem(unit) == "is a unit");
  }
  CHECK_FALSE(grammar::name_problem("MM"));  // units are case-sensitive
  for (const char* kind : {"JOINT", "joint", "Bone", "TENDON", "pulley", "LIGAMENT", "MUSCLE",
                           "SPHERE", "cylinder", "MIRROR", "NODE"}) {
    INFO(kind);
    CHECK(grammar::name_problem(kind)->find("statement kind") != std::string::npos);
  }
  for (const char* c : {"pi", "nan", "inf", "infinity"}) {
    INFO(c);
    CHECK(grammar::name_problem(c) == "is a constant of the language");
  }
  CHECK_FALSE(grammar::name_problem("PI"));  // the palmar interossei (examples/synthesis)
}

TEST_CASE("every keyword, command and unit of the grammar is refused") {
  // Read from the rules themselves, so a word added to the grammar cannot be forgotten here.
  std::ifstream in(std::string(SINEW_SOURCE_DIR) + "/grammar/internal/rules.hpp");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  const std::string rules = text.str();
  const std::regex word(R"re(TAO_PEGTL_STRING\("([A-Za-z_][A-Za-z0-9_]*)"\))re");
  int words = 0;
  for (auto it = std::sregex_iterator(rules.begin(), rules.end(), word);
       it != std::sregex_iterator(); ++it, ++words) {
    const std::string w = (*it)[1].str();
    INFO(w);
    CHECK(grammar::name_problem(w));
  }
  CHECK(words >= 18 + 11);  // the keywords and commands, the units that are words
}
