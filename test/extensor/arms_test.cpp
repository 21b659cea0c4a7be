// Moment arms and joint torques of the extensor finger (studies/extensor/finger.sinew,
// Winslow's rhombus, Case I), against the closed forms its geometry gives: a strand wrapped
// over a sphere centred on a joint, its path in the plane normal to the flexion axis, has a
// moment arm of minus the sphere's radius (MCP 10, PIP 8, DIP 6 mm: EC, CD, EH extend).
#include "runtime/arms.hpp"

#include <catch2/catch.hpp>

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
