// The full language: units, names, loops, conditions, submodels, mirrors, cases, variants.
#include <catch2/catch.hpp>
#include <cmath>

#include "test/frontend/helpers.hpp"

using sinew::test::compile_text;
using sinew::test::Compiled;
using namespace sinew;

TEST_CASE("quantities convert to internal units; bare numbers take the slot's legacy unit") {
  Compiled c;
  compile_text(c,
               "let L = 2 cm\nA = JOINT 1 cm 0 mm 0.001 m 2\nB = JOINT (20, 0, 0) mm 2 mm\n"
               "T = TENDON A B (L - 1 mm) 1 GPa 0.5 mm\nU = TENDON A B 19 1e9 0.5\n");
  INFO(c.text());
  REQUIRE(c.model);
  CHECK(c.model->nodes[0].position[0] == Approx(10));
  CHECK(c.model->nodes[0].position[2] == Approx(1));
  CHECK(c.model->nodes[1].position[0] == Approx(20));
  const auto& t = c.model->elements[0];
  const auto& u = c.model->elements[1];
  CHECK(t.rest_length == Approx(19));
  CHECK(t.modulus == Approx(1000));
  CHECK(t.law.ea == Approx(u.law.ea));
}

TEST_CASE("dimension errors are reported at the expression") {
  Compiled c;
  compile_text(c, "let a = 25 mm + 3 N\n");
  REQUIRE(c.has("E0301"));
  const auto d = c.diags.sorted()[0];
  CHECK(d.labels[0].span.begin == 8);
  CHECK(d.labels[0].span.end == 19);
  Compiled slot;
  compile_text(slot, "A = JOINT 0 0 0 1\nB = JOINT 1 0 0 1\nT = TENDON A B 5 N 1e9 0.5\n");
  CHECK(slot.has("E0301"));
  Compiled cascade;  // a failed `let` is reported once, not again at each use
  compile_text(cascade,
               "let bad = 25 mm + 3 N\nlet twice = 2 * bad\nparam p = (1, 2, 3)\n"
               "let q = p + 1\n");
  INFO(cascade.text());
  CHECK(cascade.codes() == std::vector<std::string>{"E0301", "E0304"});
}

TEST_CASE("functions, vectors and booleans") {
  Compiled c;
  compile_text(c,
               "let h = sqrt(3 mm * 3 mm + 4 mm * 4 mm)\nlet ang = atan2(1 mm, 1 mm)\n"
               "let v = cross((1, 0, 0), (0, 1, 0)) * 2 mm\n"
               "if h == 5 mm && !(ang > 1 rad) {\n  A = JOINT v (max(h, 1 mm))\n}\n");
  INFO(c.text());
  REQUIRE(c.model);
  REQUIRE(c.model->nodes.size() == 1);
  CHECK(c.model->nodes[0].position[2] == Approx(2));
  CHECK(c.model->nodes[0].radius == Approx(5));
}

TEST_CASE("a plain 0 in a vector takes the other components' dimension") {
  Compiled c;
  compile_text(
      c,
      "param load = 10 N\nlet d = 3 mm\nA = JOINT (d, 0, 0) 1 mm /GROUNDED\n"
      "B = JOINT (0, -d, 0) 1\nT = TENDON A B 4 1e9 0.5\ncase c { load B (0, -load, 0) }\n");
  INFO(c.text());
  REQUIRE(c.model);
  CHECK(c.model->nodes[0].position[0] == Approx(3));
  CHECK(c.model->nodes[1].position[1] == Approx(-3));
  REQUIRE(c.model->cases.size() == 1);
  REQUIRE(c.model->cases[0].loads.size() == 1);
  CHECK(c.model->cases[0].loads[0].force[1] == Approx(-10));
  Compiled mixed;  // a zero with a unit still has to agree
  compile_text(mixed, "param load = 10 N\nlet v = (0 mm, -load, 0)\n");
  CHECK(mixed.has("E0301"));
  Compiled nonzero;  // so does a plain number that is not 0
  compile_text(nonzero, "param load = 10 N\nlet v = (1, -load, 0)\n");
  CHECK(nonzero.has("E0301"));
}

TEST_CASE("names: unknown with a suggestion, use before definition, no redefinition") {
  Compiled a;
  compile_text(a, "let length = 1 mm\nlet w = lenght\n");
  CHECK(a.has("E0302"));
  CHECK(a.text().find("did you mean `length`?") != std::string::npos);
  Compiled b;
  compile_text(b, "let a = b\nlet b = 1\n");
  CHECK(b.has("E0303"));
  Compiled r;
  compile_text(r, "let a = 1\nlet a = 2\n");
  CHECK(r.has("E0308"));
}

TEST_CASE("params are recorded and overridden with unit checks") {
  frontend::CompileOptions opt;
  opt.sets.push_back({"spacing", "3 cm", {}});
  Compiled c;
  compile_text(c, "param spacing = 1 cm\nA = JOINT spacing 0 0 1\n", opt);
  INFO(c.text());
  REQUIRE(c.model);
  CHECK(c.model->nodes[0].position[0] == Approx(30));
  REQUIRE(c.model->params.size() == 1);
  CHECK(c.model->params[0].unit == "cm");
  CHECK(c.model->params[0].value == Approx(30));
  CHECK(c.model->params[0].used);
  frontend::CompileOptions bare;
  bare.sets.push_back({"spacing", "2", {}});
  Compiled b;
  compile_text(b, "param spacing = 1 cm\nA = JOINT spacing 0 0 1\n", bare);
  REQUIRE(b.model);
  CHECK(b.model->nodes[0].position[0] == Approx(20));  // a bare override is in the param's unit
  frontend::CompileOptions wrong;
  wrong.sets.push_back({"spacing", "3 N", {}});
  Compiled w;
  compile_text(w, "param spacing = 1 cm\n", wrong);
  CHECK(w.has("E0312"));
  frontend::CompileOptions unknown;
  unknown.sets.push_back({"spacin", "3 mm", {}});
  Compiled u;
  compile_text(u, "param spacing = 1 cm\n", unknown);
  CHECK(u.has("E0311"));
}

TEST_CASE("loops unroll with indexed names; the expansion limit names the loop") {
  Compiled c;
  compile_text(c,
               "for i in 0..3 {\n  J[i] = JOINT (i * 10) 0 0 1\n}\n"
               "for i in 1..3 {\n  T[i] = TENDON J[i - 1] J[i] 10 1e9 0.5\n}\n");
  INFO(c.text());
  REQUIRE(c.model);
  CHECK(c.model->nodes.size() == 4);
  CHECK(c.model->nodes[3].name == "J[3]");
  CHECK(c.model->elements[2].name == "T[3]");
  CHECK(c.model->prov(c.model->elements[2].prov).frames.at(0).what == "in loop `i = 3`");
  frontend::CompileOptions opt;
  opt.expansion_limit = 100;
  Compiled big;
  compile_text(big, "for outer in 1..20 {\n  for inner in 1..20 {\n    let x = 1\n  }\n}\n", opt);
  REQUIRE(big.has("E0320"));
  CHECK(big.text().find("loop `outer`") != std::string::npos);
}

TEST_CASE("else if picks the first true branch") {
  for (int n : {1, 2, 3}) {
    Compiled c;
    compile_text(c, "let n = " + std::to_string(n) +
                        "\nif n == 1 {\n  A = JOINT 1 0 0 1\n} else if n == 2 {\n"
                        "  B = JOINT 2 0 0 1\n} else {\n  C = JOINT 3 0 0 1\n}\n");
    INFO(c.text());
    REQUIRE(c.model);
    REQUIRE(c.model->nodes.size() == 1);
    CHECK(c.model->nodes[0].name == std::string(1, static_cast<char>('A' + n - 1)));
  }
}

TEST_CASE("an error inside a loop says which iteration") {
  Compiled c;
  compile_text(c, "for i in 1..3 {\n  J[i] = JOINT 0 0 0 (2 - i)\n}\n");
  CHECK(c.has("E0206"));
  CHECK(c.text().find("in loop `i = 2`") != std::string::npos);
}

TEST_CASE("submodels: ports, typed defaulted parameters, member paths") {
  Compiled c;
  compile_text(c,
               "submodel Band(A, B, L = 10 mm, r = 0.5 mm) {\n  M = JOINT 5 5 0 1\n"
               "  S1 = TENDON A M L 1 GPa r\n  S2 = TENDON M B L 1 GPa r\n}\n"
               "P = JOINT 0 0 0 1 /GROUNDED\nQ = JOINT 10 0 0 1 /GROUNDED\n"
               "radial = Band P Q L=12 mm\nulnar = Band Q P\n"
               "X = TENDON radial.M ulnar.M 1 1e9 0.5\n");
  INFO(c.text());
  REQUIRE(c.model);
  auto m = c.model->find_element("radial.S1");
  REQUIRE(m);
  CHECK(c.model->element(*m).rest_length == Approx(12));
  CHECK(c.model->element(*c.model->find_element("ulnar.S1")).rest_length == Approx(10));
  CHECK(c.model->node(c.model->element(*m).path[0]).name == "P");
  CHECK(c.model->node(c.model->element(*c.model->find_element("X")).path[1]).name == "ulnar.M");
}

TEST_CASE("submodel errors: missing port, wrong parameter type, recursion") {
  const char* sub =
      "submodel Band(A, B, L = 10 mm) {\n  S = TENDON A B L 1e9 0.5\n}\nP = JOINT 0 0 0 1\n";
  Compiled missing;
  compile_text(missing, std::string(sub) + "b = Band P\n");
  CHECK(missing.has("E0331"));
  Compiled type;
  compile_text(type, std::string(sub) + "Q = JOINT 1 0 0 1\nb = Band P Q L=3 N\n");
  CHECK(type.has("E0333"));
  Compiled rec;
  compile_text(rec,
               "submodel A(X) {\n  b = B X\n}\nsubmodel B(X) {\n  a = A X\n}\nP = JOINT 0 0 0 1\n"
               "top = A P\n");
  REQUIRE(rec.has("E0332"));
  CHECK(rec.text().find("`A` -> `B` -> `A`") != std::string::npos);
}

TEST_CASE("mirror reflects an instance across a plane") {
  Compiled c;
  compile_text(c,
               "submodel Side(A) {\n  K = JOINT 10 5 3 1 /HINGE axis=(0, 0, 1)\n"
               "  S = SPHERE (10, 5, 4) 2\n  Y = CYLINDER (10, 5, 4) (1, 0, 0) 1\n"
               "  T = TENDON A K 5 1e9 0.5 wrap=(over(S, 0, 1), over(Y, 0, -1))\n}\n"
               "O = JOINT 0 0 0 1 /GROUNDED\nradial = Side O\n"
               "ulnar = MIRROR radial normal=(0, 0, 1)\n");
  INFO(c.text());
  REQUIRE(c.model);
  auto k = c.model->find_node("ulnar.K");
  REQUIRE(k);
  CHECK(c.model->node(*k).position[2] == Approx(-3));
  CHECK(c.model->node(*k).axis[2] == Approx(-1));
  auto t = c.model->find_element("ulnar.T");
  REQUIRE(t);
  // A cylinder's side (about its reflected axis) is negated; a sphere's, defined by the
  // ends, is kept (docs/physics.md).
  CHECK(c.model->element(*t).wraps.at(0).side == 1);
  CHECK(c.model->element(*t).wraps.at(1).side == 1);
  CHECK(c.model->surface(c.model->element(*t).wraps[0].surface).name == "ulnar.S");
  CHECK(c.model->node(c.model->element(*t).path[0]).name == "O");
  REQUIRE(c.model->mirrors.size() == 1);
  CHECK(c.model->mirrors[0].nodes.size() == 1);
  const auto& frames = c.model->prov(c.model->element(*t).prov).frames;
  CHECK(frames.back().what == "in instance `ulnar` (mirror of `radial`)");
}

TEST_CASE("mirror errors: not an instance; connected off the plane") {
  Compiled a;
  compile_text(a, "O = JOINT 0 0 0 1\nm = MIRROR nothing normal=(1, 0, 0)\n");
  CHECK(a.has("E0340"));
  Compiled b;
  compile_text(b,
               "submodel Side(A) {\n  K = JOINT 10 5 3 1\n  T = TENDON A K 5 1e9 0.5\n}\n"
               "O = JOINT 0 0 1 1\nradial = Side O\nulnar = MIRROR radial normal=(0, 0, 1)\n");
  CHECK(b.has("E0340"));
}

TEST_CASE("mirror swap: an off-plane connection goes to the named image") {
  const std::string side =
      "submodel Side(A, O) {\n  K = JOINT 10 5 3 1\n  T = TENDON A K 5 1e9 0.5\n"
      "  U = TENDON O K 2 1e9 0.5\n}\nM = JOINT 0 0 0 1 /GROUNDED\n"
      "Or = JOINT 10 5 2 1 /GROUNDED\nOu = JOINT 10 5 -2 1 /GROUNDED\nradial = Side M Or\n";
  Compiled c;
  compile_text(c, side + "ulnar = MIRROR radial normal=(0, 0, 1) swap=(Or, Ou)\n");
  INFO(c.text());
  REQUIRE(c.model);
  auto u = c.model->find_element("ulnar.U");
  REQUIRE(u);
  CHECK(c.model->node(c.model->element(*u).path[0]).name == "Ou");
  CHECK(c.model->node(c.model->element(*u).path[1]).name == "ulnar.K");
  auto t = c.model->find_element("ulnar.T");
  REQUIRE(t);
  CHECK(c.model->node(c.model->element(*t).path[0]).name == "M");  // on the plane: itself
  REQUIRE(c.model->mirrors.size() == 1);
  CHECK(c.model->mirrors[0].nodes.size() == 2);  // K and the swapped pair (for W1013)
  Compiled odd;
  compile_text(odd, side + "ulnar = MIRROR radial normal=(0, 0, 1) swap=(Or)\n");
  CHECK(odd.has("E0340"));
  Compiled unknown;
  compile_text(unknown, side + "ulnar = MIRROR radial normal=(0, 0, 1) swap=(Or, Ox)\n");
  CHECK(unknown.has("E0201"));
  Compiled missing;
  compile_text(missing, side + "ulnar = MIRROR radial normal=(0, 0, 1)\n");
  CHECK(missing.has("E0340"));
  CHECK(missing.text().find("swap=(Or, IMAGE)") != std::string::npos);
}

TEST_CASE("cases, reports and variants") {
  const char* text =
      "variant topology = winslow | garcia_elias\n"
      "A = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1\n"
      "if topology == \"winslow\" {\n  M = MUSCLE A B 9 1e9 0.5 law=force_source\n} else {\n"
      "  M = MUSCLE A B 8 1e9 0.5 law=force_source\n}\n"
      "case I {\n  force M 10 N\n}\ncase II {\n  mode forces\n  length M 7 mm\n"
      "  load B (0, -1, 0) N\n}\nreport M\n";
  Compiled c;
  compile_text(c, text);
  INFO(c.text());
  REQUIRE(c.model);
  REQUIRE(c.model->cases.size() == 2);
  CHECK(c.model->cases[0].muscles.at(0).force == Approx(10));
  CHECK(c.model->cases[1].mode == ir::ProblemMode::forces);
  CHECK(c.model->cases[1].muscles.at(0).rest_length == Approx(7));
  CHECK(c.model->cases[1].loads.at(0).force[1] == Approx(-1));
  REQUIRE(c.model->variants.size() == 1);
  CHECK(c.model->variants[0].choices.size() == 2);
  CHECK(c.model->variants[0].chosen == "winslow");
  CHECK(c.model->elements[0].rest_length == Approx(9));
  CHECK(c.model->reports.size() == 1);
  frontend::CompileOptions opt;
  opt.variants.push_back({"topology", "garcia_elias", {}});
  Compiled g;
  compile_text(g, text, opt);
  REQUIRE(g.model);
  CHECK(g.model->elements[0].rest_length == Approx(8));
  CHECK(g.model->variants[0].chosen == "garcia_elias");
  frontend::CompileOptions bad;
  bad.variants.push_back({"topology", "winslw", {}});
  Compiled b;
  compile_text(b, text, bad);
  CHECK(b.has("E0361"));
  frontend::CompileOptions unknown;
  unknown.variants.push_back({"topolgy", "winslow", {}});
  Compiled u;
  compile_text(u, text, unknown);
  CHECK(u.has("E0360"));
}

TEST_CASE("laws from constructors and the stdlib") {
  frontend::CompileOptions opt;
  opt.stdlib_path = std::string(SINEW_SOURCE_DIR) + "/stdlib";
  Compiled c;
  compile_text(c,
               "import materials\nA = JOINT 0 0 0 1\nB = JOINT 10 0 0 1\n"
               "T = TENDON A B 10 tendon_E 0.5 law=tendon_toe\n"
               "U = TENDON A B 10 1e9 0.5 law=table((0, 0 N), (0.1, 5 N))\n"
               "M = MUSCLE A B 10 1e9 0.5 law=force_source(20 N)\n",
               opt);
  INFO(c.text());
  REQUIRE(c.model);
  const auto& t = c.model->elements[0];
  CHECK(t.law.kind == ir::LawKind::toe_linear);
  CHECK(t.law.params.at(0) == Approx(0.02));
  CHECK(t.modulus == Approx(1200));
  CHECK(c.model->elements[1].law.points.size() == 2);
  CHECK(c.model->elements[2].law.params.at(0) == Approx(20));
}

TEST_CASE("a joint's declared flexion axis: a unit vector on a ball joint only") {
  Compiled ok;
  compile_text(
      ok, "J = JOINT 0 0 0 1 /GROUNDED flexion=(0, 0, 2)\nK = JOINT 1 0 0 1 flexion=(3, 4, 0)\n");
  REQUIRE(ok.model);
  CHECK(ok.model->nodes[0].flexion == ir::Vec3{0, 0, 1});
  CHECK(ok.model->nodes[1].flexion[0] == Approx(0.6));
  CHECK(ok.model->nodes[1].flexion[1] == Approx(0.8));
  Compiled zero;
  compile_text(zero, "J = JOINT 0 0 0 1 /GROUNDED flexion=(0, 0, 0)\n");
  CHECK(zero.has("E0206"));
  CHECK(zero.text().find("a flexion axis must not be zero") != std::string::npos);
  Compiled hinge;
  compile_text(hinge, "J = JOINT 0 0 0 1 /HINGE axis=(0, 0, 1) flexion=(0, 1, 0)\n");
  CHECK_FALSE(hinge.model);
  CHECK(hinge.text().find("`flexion` declares a ball joint's axis") != std::string::npos);
  CHECK(hinge.text().find("a hinge turns about its `axis=`") != std::string::npos);
  Compiled unit;
  compile_text(unit, "J = JOINT 0 0 0 1 /GROUNDED flexion=(1 mm, 0, 0)\n");
  CHECK_FALSE(unit.model);
}
