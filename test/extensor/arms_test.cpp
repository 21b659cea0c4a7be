// Moment arms and joint torques of the extensor finger (studies/extensor/finger.sinew,
// Winslow's rhombus, Case I), against the closed forms its geometry gives: a strand wrapped
// over a sphere centred on a joint, its path in the plane normal to the flexion axis, has a
// moment arm of minus the sphere's radius (MCP 10, PIP 8, DIP 6 mm: EC, CD, EH extend).
#include "runtime/arms.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "test/extensor/study.hpp"

using namespace sinew;

namespace {

ir::Model finger() { return extensor_test::compile({}); }  // the model as written

double arm(const ir::Model& m, const runtime::JointMechanics& jm, std::string_view element,
           std::string_view joint, std::string_view axis) {
  for (const auto& a : jm.moment_arms)
    if (m.element(a.element).name == element && m.node(jm.joints[a.joint].node).name == joint &&
        jm.joints[a.joint].axes[a.axis].name == axis)
      return a.moment_arm;
  FAIL("no moment arm of " << element << " about " << joint << " " << axis);
  return 0;
}

}  // namespace

TEST_CASE("extensor finger: moment arms of EC, CD, EH are the joint spheres' radii") {
  const ir::Model m = finger();
  const runtime::CaseResult c = runtime::solve_case(m, ir::CaseId(0));
  REQUIRE(c.report.converged());
  const runtime::JointMechanics jm = runtime::joint_mechanics(m, c, ir::CaseId(0));
  REQUIRE(jm.joints.size() == 3);  // MCP, PIP, DIP: ball joints, three axes each
  for (const auto& j : jm.joints) {
    REQUIRE(j.axes.size() == 3);
    CHECK(j.axes[0].axis[1] == Approx(1));  // flexion about +y (radial)
  }
  CHECK(arm(m, jm, "EC", "MCP", "flexion") == Approx(-10).epsilon(1e-9));
  CHECK(arm(m, jm, "CD", "PIP", "flexion") == Approx(-8).epsilon(1e-9));
  CHECK(arm(m, jm, "EH", "DIP", "flexion") == Approx(-6).epsilon(1e-9));
  CHECK(arm(m, jm, "EC", "MCP", "abduction") == Approx(0).margin(1e-9));
  // The interossei flex the MCP and abduct it, radial (DI) and ulnar (PI) alike.
  const double di = arm(m, jm, "DI", "MCP", "flexion");
  CHECK(di > 0);
  CHECK(arm(m, jm, "PI", "MCP", "flexion") == Approx(di).epsilon(1e-9));
  CHECK(arm(m, jm, "DI", "MCP", "abduction") > 0);
  CHECK(arm(m, jm, "PI", "MCP", "abduction") ==
        Approx(-arm(m, jm, "DI", "MCP", "abduction")).epsilon(1e-9));
  // The supports balance the strands about the PIP and DIP exactly. At the MCP the balance is
  // the moment the runtime's anchored-cylinder transfer misplaces (docs/physics.md).
  for (const auto& t : jm.torques)
    if (m.node(jm.joints[t.joint].node).name != "MCP")
      CHECK(t.torque + t.other == Approx(0).margin(1e-6 * (1 + std::abs(t.torque))));
}

// The published comparison (docs/physics.md, "Measured on the finger"): the extensor moment
// arms at the PIP and DIP of VC-1998 (studies/extensor/published_moment_arms.csv, negative:
// extension) against the model's central slip CD (PIP) and terminal tendon EH (DIP). Both
// extend and both fall distally, as published; the model's are 2.9x and 4x larger (its joint
// spheres are the bones' heads, not the tendons' distance from the joint centres). The test
// holds the signs, the distal fall and the factors, so a recalibrated model that changes
// them has to change the docs too.
TEST_CASE("extensor finger: PIP and DIP extensor moment arms against VC-1998") {
  const ir::Model m = finger();
  const runtime::CaseResult c = runtime::solve_case(m, ir::CaseId(0));
  REQUIRE(c.report.converged());
  const runtime::JointMechanics jm = runtime::joint_mechanics(m, c, ir::CaseId(0));
  std::ifstream in(SINEW_SOURCE_DIR "/studies/extensor/published_moment_arms.csv");
  REQUIRE(in);
  std::string line;
  std::getline(in, line);  // header
  std::map<std::string, double> published;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string joint, axis, strand, value;
    std::getline(row, joint, ',');
    std::getline(row, axis, ',');
    std::getline(row, strand, ',');
    std::getline(row, value, ',');
    published[joint] = std::stod(value);
  }
  REQUIRE(published.size() == 2);
  const double pip = arm(m, jm, "CD", "PIP", "flexion"), dip = arm(m, jm, "EH", "DIP", "flexion");
  CHECK(pip < 0);
  CHECK(dip < 0);
  CHECK(published["PIP"] < 0);
  CHECK(published["DIP"] < 0);
  CHECK(std::abs(pip) > std::abs(dip));  // falls distally, as published
  CHECK(std::abs(published["PIP"]) > std::abs(published["DIP"]));
  CHECK(pip / published["PIP"] == Approx(8 / 2.75).epsilon(1e-6));
  CHECK(dip / published["DIP"] == Approx(6 / 1.5).epsilon(1e-6));
}
