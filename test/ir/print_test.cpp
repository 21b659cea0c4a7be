#include "ir/print.hpp"

#include <catch2/catch.hpp>

#include "sample_model.hpp"

using namespace sinew;

TEST_CASE("print gives one stable line per entity, names beside ids", "[ir][print]") {
  support::SourceManager sm;
  ir::Model m = test::sample_model(sm);
  std::string expected =
      "ir \"m.sinew\"\n"
      "node #0 `A` grounded position (0, 0, 0) radius 1\n"
      "node #1 `B` free position (10, 0, 0) radius 1\n"
      "node #2 `C` grounded position (20, 0, 0) radius 1\n"
      "node #3 `I` insertion position (5, 0, 0) radius 1 bone #0 `AC` t 0.5\n"
      "element #0 `AC` bone path [#0 `A`, #2 `C`] rest_length 10 modulus 1000 radius 0.5 law "
      "linear ea 785.398\n"
      "element #1 `AB` tendon path [#0 `A`, #1 `B`] rest_length 10 modulus 1000 radius 0.5 law "
      "tension_linear ea 785.398\n"
      "  wrap segment 0 surface #0 `S` side +1\n"
      "element #2 `M` muscle path [#1 `B`, #2 `C`] rest_length 10 modulus 1000 radius 0.5 law "
      "length_actuator ea 785.398\n"
      "surface #0 `S` sphere center (5, 1, 0) radius 0.5\n"
      "case #0 `I` posture\n"
      "  muscle #2 `M` force 25\n"
      "  load #1 `B` force (0, -1, 0)\n"
      "report #1 `AB`\n"
      "param #0 `n` = 3 mm\n"
      "variant #0 `topo` choices [a, b] chosen a\n";
  CHECK(ir::print(m, false) == expected);
}

TEST_CASE("print writes doubles in shortest round-trip form", "[ir][print]") {
  support::SourceManager sm;
  ir::Model m = test::sample_model(sm);
  m.nodes[1].position = {0.1, 1e-300, 123456789.125};
  std::string text = ir::print(m, false);
  CHECK(text.find("position (0.1, 1e-300, 123456789.125)") != std::string::npos);
}

TEST_CASE("print with locations adds file:line:col and frames", "[ir][print]") {
  support::SourceManager sm;
  ir::Model m = test::sample_model(sm);
  std::string text = ir::print(m, true, &sm);
  CHECK(text.find("node #0 `A` grounded position (0, 0, 0) radius 1 @ m.sinew:1:1\n") !=
        std::string::npos);
  CHECK(text.find("node #1 `B` free position (10, 0, 0) radius 1 @ m.sinew:2:1\n"
                  "  via loop `i = 3` @ m.sinew:2:3\n") != std::string::npos);
  // Without a source manager spans are byte ranges; a broken id never crashes the printer.
  m.nodes[0].prov = ir::ProvId(9);
  m.elements[0].path[0] = ir::NodeId(42);
  std::string raw = ir::print(m, true);
  CHECK(raw.find("@ prov #9 ?") != std::string::npos);
  CHECK(raw.find("path [#42 ?, #2 `C`]") != std::string::npos);
  CHECK(raw.find("@ file#0[28..29)") != std::string::npos);
}

TEST_CASE("print is deterministic", "[ir][print]") {
  support::SourceManager sm;
  ir::Model m = test::sample_model(sm);
  CHECK(ir::print(m, true, &sm) == ir::print(m, true, &sm));
}

TEST_CASE("print gives a param in the unit it was written in", "[ir][print]") {
  support::SourceManager sm;
  ir::Model m = test::sample_model(sm);
  m.params = {{"sp", 10, "cm", m.params[0].prov, true, 10},
              {"E", 2000, "GPa", m.params[0].prov, true, 1000},
              {"a", 30 * 0.017453292519943295, "deg", m.params[0].prov, true, 0.017453292519943295}};
  const std::string text = ir::print(m, false);
  CHECK(text.find("param #0 `sp` = 1 cm\n") != std::string::npos);
  CHECK(text.find("param #1 `E` = 2 GPa\n") != std::string::npos);
  CHECK(text.find("param #2 `a` = 30 deg\n") != std::string::npos);
}
