#include "ir/verify.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>

#include "sample_model.hpp"

using namespace sinew;
using namespace sinew::ir;

namespace {

// Verifies a sample model after `breakit` and returns the messages of the E0009s reported.
std::vector<std::string> failures(const std::function<void(Model&)>& breakit) {
  support::SourceManager sm;
  Model m = test::sample_model(sm);
  breakit(m);
  support::DiagnosticEngine diags(sm);
  bool ok = verify(m, diags);
  std::vector<std::string> out;
  for (const auto& d : diags.diagnostics()) {
    REQUIRE(d.code == support::Code::internal_error);
    REQUIRE(d.severity == support::Severity::error);
    out.push_back(d.message);
  }
  REQUIRE(ok == out.empty());
  return out;
}

std::vector<std::string> one(const std::string& msg) { return {msg}; }
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

TEST_CASE("verify accepts the well-formed sample", "[ir][verify]") {
  CHECK(failures([](Model&) {}).empty());
}

TEST_CASE("verify rejects bad element paths", "[ir][verify]") {
  CHECK(failures([](Model& m) { m.elements[1].path = {NodeId(0)}; }) ==
        std::vector<std::string>{
            "internal error: element #1 `AB` has a path of 1 node(s) (needs >= 2)",
            "internal error: element #1 `AB` wraps segment 0, which does not exist"});
  CHECK(failures([](Model& m) {
          m.elements[1].path = {NodeId(0), NodeId(9)};
        }) == one("internal error: element #1 `AB` path[1] is node id 9 out of range"));
  CHECK(failures([](Model& m) {
          m.elements[2].path = {NodeId(1), NodeId(1)};
        }) == one("internal error: element #2 `M` segment 0 joins node `B` to itself"));
}

TEST_CASE("verify rejects non-finite and non-positive values", "[ir][verify]") {
  CHECK(failures([](Model& m) { m.elements[0].rest_length = 0; }) ==
        one("internal error: element #0 `AC` has rest length 0 mm (must be finite and > 0)"));
  CHECK(failures([](Model& m) { m.elements[0].law.ea = 0; }) ==
        one("internal error: element #0 `AC` has EA = 0 N for a linear law"));
  CHECK(failures([](Model& m) { m.nodes[1].position[2] = kNaN; }) ==
        one("internal error: node #1 `B` has a non-finite position"));
  CHECK(failures([](Model& m) { m.elements[1].modulus = kInf; }).size() == 1);
  CHECK(failures([](Model& m) { m.surfaces[0].radius = -1; }) ==
        one("internal error: surface #0 `S` has radius -1 mm (must be finite and > 0)"));
  CHECK(failures([](Model& m) { m.cases[0].loads[0].force[0] = kInf; }) ==
        one("internal error: case #0 `I` has a non-finite point load"));
}

TEST_CASE("verify checks insertions", "[ir][verify]") {
  CHECK(failures([](Model& m) { m.nodes[3].t = 1.5; }) ==
        one("internal error: node #3 `I` has insertion parameter t = 1.5 outside [0, 1]"));
  CHECK(failures([](Model& m) { m.nodes[3].bone = ElementId(1); }) ==
        one("internal error: node #3 `I` inserts on `AB`, which is a tendon, not a bone"));
  CHECK(failures([](Model& m) { m.nodes[3].bone.reset(); }) ==
        one("internal error: node #3 `I` is an insertion without a valid bone element"));
}

TEST_CASE("verify checks wraps, surfaces, cases and references", "[ir][verify]") {
  CHECK(failures([](Model& m) { m.elements[1].wraps[0].surface = SurfaceId(4); }) ==
        one("internal error: element #1 `AB` wraps over surface id 4 out of range"));
  CHECK(failures([](Model& m) { m.cases[0].muscles[0].element = ElementId(7); }) ==
        one("internal error: case #0 `I` sets element id 7 out of range"));
  CHECK(failures([](Model& m) { m.cases[0].loads[0].node = NodeId(-1); }) ==
        one("internal error: case #0 `I` loads node id -1 out of range"));
  CHECK(failures([](Model& m) { m.reports.push_back(ElementId(3)); }) ==
        one("internal error: report names element id 3 out of range"));
  CHECK(failures([](Model& m) { m.variants[0].chosen = "c"; }) ==
        one("internal error: variant `topo` chose `c`, which is not one of its choices"));
  CHECK(failures([](Model& m) { m.nodes[2].name = "A"; }) ==
        one("internal error: two nodes are named `A`"));
  CHECK(failures([](Model& m) {
          m.surfaces[0].kind = SurfaceKind::cylinder;
          m.surfaces[0].axis = {0, 0, 2};
        }) == one("internal error: surface #0 `S` is a cylinder whose axis is not a unit vector"));
}

TEST_CASE("verify checks provenance", "[ir][verify]") {
  CHECK(failures([](Model& m) { m.nodes[0].prov = ProvId(5); }) ==
        one("internal error: node #0 `A` has provenance id 5 out of range (0..2)"));
  CHECK(failures([](Model& m) { m.provenance[1].span.end = 100000; }) ==
        one("internal error: provenance #1 has a span outside its file"));
}

TEST_CASE("verify points at the entity's statement", "[ir][verify]") {
  support::SourceManager sm;
  Model m = test::sample_model(sm);
  m.nodes[1].position[0] = kNaN;
  support::DiagnosticEngine diags(sm);
  REQUIRE_FALSE(verify(m, diags));
  REQUIRE(diags.diagnostics().size() == 1);
  const auto* primary = diags.diagnostics()[0].primary();
  REQUIRE(primary);
  CHECK(primary->span.begin == 28);
}
