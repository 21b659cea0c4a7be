#include "report/results.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "report/joints.hpp"
#include "engine/solve_report.hpp"

using namespace sinew;
using nlohmann::json;

namespace {

// Two grounded ends, one free junction, two tendons; results as a solver would give them.
ir::Model two_strands(support::SourceManager& sm) {
  support::FileId f = sm.add(
      "v.sinew", "A = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1\nC = JOINT 20 0 0 1 /GROUNDED\n");
  ir::Model m;
  m.source = "v.sinew";
  m.provenance = {
      {support::Span{f, 0, 1}, {}}, {support::Span{f, 28, 29}, {}}, {support::Span{f, 47, 48}, {}}};
  m.nodes = {{"A", ir::NodeKind::grounded, {0, 0, 0}, 1, {}, {}, {}, 0, {}, ir::ProvId(0)},
             {"B", ir::NodeKind::free, {10, 0, 0}, 1, {}, {}, {}, 0, {}, ir::ProvId(1)},
             {"C", ir::NodeKind::grounded, {20, 0, 0}, 1, {}, {}, {}, 0, {}, ir::ProvId(2)}};
  for (int i = 0; i < 2; ++i) {
    ir::Element e;
    e.name = i == 0 ? "AB" : "BC";
    e.path = {ir::NodeId(i), ir::NodeId(i + 1)};
    e.rest_length = 10;
    e.prov = ir::ProvId(0);
    m.elements.push_back(e);
  }
  return m;
}

runtime::CaseResult solved(std::string name) {
  runtime::CaseResult r;
  r.name = std::move(name);
  r.report.iterations = 7;
  r.report.residual = 3.1e-11;
  r.elements.resize(2);
  r.elements[0].tension = 5.41, r.elements[0].length = 12.3, r.elements[0].rest_length = 12.0;
  r.elements[1].length = 9.5, r.elements[1].rest_length = 10.0, r.elements[1].slack = true;
  r.nodes.resize(3);
  r.nodes[0].position = {0, 0, 0}, r.nodes[0].reaction = ir::Vec3{-1.5, 0, 0};
  r.nodes[1].position = {10, -2.25, 0};
  r.nodes[2].position = {20, 0, 0}, r.nodes[2].reaction = ir::Vec3{1.5, 0, -0.0001};
  return r;
}

runtime::CaseResult unsolved(std::string name) {
  runtime::CaseResult r = solved(std::move(name));
  r.report.status = runtime::Status::max_iterations;
  r.report.solver = runtime::SolverKind::relax;
  r.report.iterations = 200000;
  r.report.residual = 3.25;
  r.report.worst_node = ir::NodeId(1);
  return r;
}

}  // namespace

TEST_CASE("result JSON has exactly CLI.md's keys", "[cli][results]") {
  support::SourceManager sm;
  ir::Model m = two_strands(sm);
  json j = json::parse(cli::render_json(m, {solved("I")}));
  CHECK(j["sinew_result_version"] == 1);
  CHECK(j["model"] == "v.sinew");
  const json& c = j["cases"][0];
  CHECK(c["name"] == "I");
  CHECK(c["solver"] == "newton");
  CHECK(c["converged"] == true);
  CHECK(c["iterations"] == 7);
  CHECK(c["residual_N"] == 3.1e-11);
  CHECK(c["elements"][0] == json::parse(R"({"name": "AB", "kind": "tendon", "tension_N": 5.41,
      "length_mm": 12.3, "rest_length_mm": 12.0, "slack": false})"));
  CHECK(c["elements"][1]["slack"] == true);
  CHECK(c["nodes"][1] ==
        json::parse(
            R"({"name": "B", "kind": "free", "position_mm": [10, -2.25, 0], "reaction_N": null})"));
  CHECK(c["nodes"][0]["reaction_N"] == json::array({-1.5, 0, 0}));
}

TEST_CASE("an unconverged case is not printed as if solved", "[cli][results]") {
  support::SourceManager sm;
  ir::Model m = two_strands(sm);
  json j = json::parse(cli::render_json(m, {unsolved("II")}));
  CHECK(j["cases"][0]["converged"] == false);
  CHECK(j["cases"][0]["status"] == "max_iterations");
  CHECK(j["cases"][0]["elements"].empty());
  CHECK(j["cases"][0]["worst_node"] == "B");
  std::string table = cli::render_table(m, {unsolved("II")});
  CHECK(table ==
        "case `II` (relax): NOT solved (max_iterations) after 200000 iterations, residual 3.25 N "
        "at node `B`; no results\n");
  CHECK(cli::render_csv(m, {unsolved("II")}) ==
        "case,solver,element,kind,tension_N,length_mm,rest_length_mm,slack\n");
}

TEST_CASE("the table is aligned with units in the headers", "[cli][results]") {
  support::SourceManager sm;
  ir::Model m = two_strands(sm);
  std::string expected =
      "case `I` (newton): converged in 7 iterations, residual 3.1e-11 N\n"
      "\n"
      "element  kind    tension (N)  length (mm)  rest length (mm)  slack\n"
      "AB       tendon        5.410       12.300            12.000\n"
      "BC       tendon        0.000        9.500            10.000  slack\n"
      "\n"
      "node  kind      x (mm)  y (mm)  z (mm)  Rx (N)  Ry (N)  Rz (N)\n"
      "A     grounded   0.000   0.000   0.000  -1.500   0.000   0.000\n"
      "B     free      10.000  -2.250   0.000\n"
      "C     grounded  20.000   0.000   0.000   1.500   0.000   0.000\n";
  CHECK(cli::render_table(m, {solved("I")}) == expected);
}

TEST_CASE("reports restrict the listed elements; csv rows per element", "[cli][results]") {
  support::SourceManager sm;
  ir::Model m = two_strands(sm);
  m.reports = {ir::ElementId(1)};
  CHECK(cli::render_csv(m, {solved("I"), unsolved("II")}) ==
        "case,solver,element,kind,tension_N,length_mm,rest_length_mm,slack\n"
        "I,newton,BC,tendon,0,9.5,10,true\n");
  json j = json::parse(cli::render_json(m, {solved("I")}));
  REQUIRE(j["cases"][0]["elements"].size() == 1);
  CHECK(j["cases"][0]["elements"][0]["name"] == "BC");
}

TEST_CASE("an unsolved case becomes S7001 at the worst node's statement", "[cli][solve]") {
  support::SourceManager sm;
  ir::Model m = two_strands(sm);
  support::DiagnosticEngine diags(sm);
  runtime::SolverOptions options;
  engine::report_unsolved(m, solved("I"), options, diags);
  CHECK(diags.diagnostics().empty());
  engine::report_unsolved(m, unsolved("II"), options, diags);
  REQUIRE(diags.diagnostics().size() == 1);
  const auto& d = diags.diagnostics()[0];
  CHECK(d.code == support::Code::not_converged);
  CHECK(d.message == "case `II` did not reach equilibrium");
  REQUIRE(d.primary());
  CHECK(d.primary()->span.begin == 28);
  REQUIRE(d.children.size() >= 2);
  CHECK(d.children[0].message == "relax stopped (max_iterations) after 200000 iterations");
  CHECK(d.children[1].message == "largest residual 3.25 N at node `B` (threshold 0.25 N)");
}

TEST_CASE("a mechanism becomes S7002 naming the node and its free direction", "[cli][solve]") {
  support::SourceManager sm;
  ir::Model m = two_strands(sm);
  support::DiagnosticEngine diags(sm);
  runtime::CaseResult r = unsolved("default");
  r.report.status = runtime::Status::mechanism;
  r.report.free_direction = {0, 0, 1};
  engine::report_unsolved(m, r, {}, diags);
  REQUIRE(diags.diagnostics().size() == 1);
  const auto& d = diags.diagnostics()[0];
  CHECK(d.code == support::Code::mechanism);
  CHECK(d.message == "node `B` is a mechanism in case `default`");
  CHECK(d.children[0].message == "it can move along (0, 0, 1) with no force resisting");
}

TEST_CASE("joint angles: flexion where two bones meet, now and at the start") {
  support::SourceManager sm;
  ir::Model m = two_strands(sm);
  for (auto& e : m.elements) e.kind = ir::ElementKind::bone;
  runtime::CaseResult r = solved("I");
  // The distal bone turned 30 deg about z at B: (10, 0, 0) -> (10 + 10 cos 30, 10 sin 30, 0).
  const double c30 = std::cos(M_PI / 6), s30 = std::sin(M_PI / 6);
  r.nodes[1].position = {10, 0, 0};
  r.nodes[2].position = {10 + 10 * c30, 10 * s30, 0};
  auto joints = cli::joint_angles(m, r);
  REQUIRE(joints.size() == 1);
  CHECK(m.node(joints[0].node).name == "B");
  CHECK(joints[0].angle_deg == Approx(30));
  CHECK(joints[0].start_deg == Approx(0).margin(1e-12));
  json j = json::parse(cli::render_json(m, {r}));
  const auto& row = j["cases"][0]["joints"][0];
  CHECK(row["name"] == "B");
  CHECK(row["bones"] == json::array({"AB", "BC"}));
  CHECK(row["change_deg"].get<double>() == Approx(30));
  CHECK(cli::render_table(m, {r}).find("flexion (deg)") != std::string::npos);
  // A third bone at B: not a joint of a chain, so no angle.
  ir::Element extra = m.elements[0];
  extra.name = "BX";
  extra.path = {ir::NodeId(1), ir::NodeId(2)};
  m.elements.push_back(extra);
  r.elements.resize(3);
  auto none = cli::joint_angles(m, r);
  CHECK(none.size() == 1);  // C now has two bones (BC, BX) and is the only joint
  CHECK(m.node(none[0].node).name == "C");
  // Tendons are never joints.
  ir::Model strands = two_strands(sm);
  CHECK(cli::joint_angles(strands, solved("I")).empty());
  CHECK(json::parse(cli::render_json(strands, {solved("I")}))["cases"][0]["joints"].empty());
}
