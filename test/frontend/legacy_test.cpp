// The paper's netlist format: meaning of every statement form and its diagnostics.
#include <catch2/catch.hpp>
#include <cmath>

#include "test/frontend/helpers.hpp"

using sinew::test::compile_text;
using sinew::test::Compiled;

TEST_CASE("legacy joints and links lower to the IR with legacy units") {
  Compiled c;
  compile_text(c,
               "% a bone and a tendon\n"
               "J1 = JOINT 0.00 0.00 0.00 2.00\n"
               "J2 = JOINT -40.00 0 0 2.00 /GROUNDED\n"
               "J3 = JOINT 0 10 0 0.5\n"
               "J1 = BONE J1 J2 40.00 1e+009 2.00\n"
               "T = TENDON J1 J3 9.5 1e9 0.5\n"
               "M = MUSCLE J3 J2 60 1e+009 2.00\n");
  INFO(c.text());
  REQUIRE(c.model);
  const auto& m = *c.model;
  REQUIRE(m.nodes.size() == 3);
  REQUIRE(m.elements.size() == 3);
  CHECK(m.nodes[1].kind == sinew::ir::NodeKind::grounded);
  CHECK(m.nodes[1].position[0] == -40.0);
  CHECK(m.nodes[0].radius == 2.0);
  const auto& bone = m.elements[0];
  CHECK(bone.name == "J1");
  CHECK(bone.kind == sinew::ir::ElementKind::bone);
  CHECK(bone.law.kind == sinew::ir::LawKind::linear);
  CHECK(bone.modulus == Approx(1000.0));  // 1e9 Pa = 1000 N/mm^2
  CHECK(bone.law.ea == Approx(1000.0 * M_PI * 4.0));
  CHECK(bone.path.size() == 2);
  CHECK(bone.path[0].value == 0);
  CHECK(bone.path[1].value == 1);
  const auto& tendon = m.elements[1];
  CHECK(tendon.law.kind == sinew::ir::LawKind::tension_linear);
  CHECK(tendon.law.ea == Approx(785.398).epsilon(1e-4));  // the paper's 0.5 mm, 1 GPa string
  CHECK(m.elements[2].law.kind == sinew::ir::LawKind::length_actuator);
  CHECK(m.elements[2].rest_length == 60.0);
  // Provenance: the statement span of each entity.
  const auto& prov = m.prov(tendon.prov);
  std::string_view text = c.sm.file(prov.span.file).text();
  CHECK(text.substr(prov.span.begin, prov.span.end - prov.span.begin) ==
        "T = TENDON J1 J3 9.5 1e9 0.5");
}

TEST_CASE("an empty file is an empty model") {
  Compiled c;
  compile_text(c, "");
  REQUIRE(c.model);
  CHECK(c.model->nodes.empty());
  Compiled d;
  compile_text(d, "% only a comment\n\n   \n");
  REQUIRE(d.model);
}

TEST_CASE("joints may be named before the line that defines them") {
  Compiled c;
  compile_text(c, "T = TENDON A B 10 1e9 0.5\nA = JOINT 0 0 0 1\nB = JOINT 10 0 0 1\n");
  INFO(c.text());
  REQUIRE(c.model);
  CHECK(c.model->elements[0].path[1].value == 1);
}

TEST_CASE("legacy diagnostics carry their codes") {
  struct Case {
    const char* text;
    const char* code;
  };
  const Case cases[] = {
      {"A = JOINT 0 0 0 1\nT = TENDON A J13 10 1e9 0.5\n", "E0201"},
      {"A = JOINT 0 0 0 1\nA = JOINT 1 0 0 1\n", "E0202"},
      {"A = JOINT 0 0 0\n", "E0203"},
      {"A = JOINT 0 0 0 1\nB = JOINT 1 0 0 1\nT = TENDON A B 10 1e9\n", "E0203"},
      {"A = JOINT 1e999 0 0 1\n", "E0204"},
      {"A = JOINT nan 0 0 1\n", "E0204"},
      {"A = JOINT inf 0 0 1\n", "E0204"},
      {"A = JOINT 0 0 0 1\nT = TENDON A A 10 1e9 0.5\n", "E0205"},
      {"A = JOINT 0 0 0 1\nB = JOINT 1 0 0 1\nT = TENDON A B 0 1e9 0.5\n", "E0206"},
      {"A = JOINT 0 0 0 1\nB = JOINT 1 0 0 1\nT = TENDON A B 1 -1e9 0.5\n", "E0206"},
      {"A = JOINT 0 0 0 -1\n", "E0206"},
      {"A = JOINT 0 0 0 1 /GROUNDDE\n", "E0207"},
      {"A = JOINT 0 0 0 1\nB = JOINT 1 0 0 1\nT = TENDOM A B 1 1e9 0.5\n", "E0208"},
      {"A = JOINT 0 0 0 1 2 3\n", "E0203"},
      {"A = JOINT 0 0 0 1\n\xff\xfe binary\n", "E0101"},
      {"A == JOINT\n", "E0100"},
  };
  for (const Case& k : cases) {
    Compiled c;
    compile_text(c, k.text);
    INFO(k.text << "\n" << c.text());
    CHECK_FALSE(c.model);
    CHECK(c.has(k.code));
  }
}

TEST_CASE("unknown joint suggests the closest name; duplicate points at the first") {
  Compiled c;
  compile_text(c, "J12 = JOINT 0 0 0 1\nJ2 = JOINT 1 0 0 1\nT = TENDON J2 J13 10 1e9 0.5\n");
  std::string t = c.text();
  INFO(t);
  CHECK(t.find("did you mean `J12`?") != std::string::npos);
  Compiled d;
  compile_text(d, "A = JOINT 0 0 0 1\nA = JOINT 1 0 0 1\n");
  CHECK(d.text().find("first defined here") != std::string::npos);
}

TEST_CASE("every syntax error of a file is reported in one run") {
  Compiled c;
  compile_text(c, "A = JOINT 0 0 0 1\nB = = JOINT\nC = JOINT 1 0 0 1\nD JOINT 2\n$$$\n");
  INFO(c.text());
  int syntax = 0;
  for (const auto& code : c.codes()) syntax += code == "E0100";
  CHECK(syntax == 3);
}

TEST_CASE("keywords and kinds are case-insensitive, flags too") {
  Compiled c;
  compile_text(c, "a = joint 0 0 0 1 /grounded\nb = Joint 1 0 0 1\nt = tendon a b 1 1e9 0.5\n");
  INFO(c.text());
  REQUIRE(c.model);
  CHECK(c.model->nodes[0].kind == sinew::ir::NodeKind::grounded);
}
