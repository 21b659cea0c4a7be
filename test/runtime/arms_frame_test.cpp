// A ball joint's declared flexion axis (`flexion=`, ir::Node::flexion) and the re-solved
// posture sweep (runtime/posture_sweep.hpp), against closed forms. Units: mm, N, rad.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "runtime/arms.hpp"
#include "runtime/posture_sweep.hpp"
#include "test/runtime/build.hpp"

namespace sinew::test {
namespace {

constexpr double kPi = std::numbers::pi;

/// A ball joint J (grounded) between B -> J along +x and J -> T turned by `turn` about +z, and
/// a strand O -> I from (-20, 8, 0) to a point 30 mm along the distal bone, 8 mm off it (+y).
struct Ball {
  Builder b;
  ir::NodeId joint, o, i;
  ir::ElementId strand;
  explicit Ball(double turn) {
    b.ground("B", {-60, 0, 0});
    joint = b.ground("J", {0, 0, 0});
    b.ground("T", {60 * std::cos(turn), 60 * std::sin(turn), 0});
    b.bone("P", ir::NodeId(0), joint);
    b.bone("D", joint, ir::NodeId(2));
    o = b.ground("O", {-20, 8, 0});
    i = b.ground("I", {30 * std::cos(turn) - 8 * std::sin(turn),
                       30 * std::sin(turn) + 8 * std::cos(turn), 0});
    strand = b.tendon("S", {o, i});
  }
};

runtime::Joint only_joint(const ir::Model& m) {
  const auto joints = runtime::find_joints(m, start_positions(m));
  REQUIRE(joints.size() == 1);
  return joints.front();
}

}  // namespace

TEST_CASE("a declared flexion axis is the ball joint's flexion axis, signed like a hinge's",
          "[runtime][arms][closed-form]") {
  SECTION("bones in line: the declared axis replaces the derived one") {
    Ball ball(0);
    const runtime::Joint derived = only_joint(ball.b.m);
    CHECK(derived.axes[0].axis[1] == Approx(1));  // the world axis least parallel to the bone
    ball.b.m.nodes[ball.joint.index()].flexion = {0, 0, 1};
    const runtime::Joint j = only_joint(ball.b.m);
    REQUIRE(j.axes.size() == 3);
    CHECK(j.axes[0].axis == ir::Vec3{0, 0, 1});
    CHECK(j.axes[1].axis[1] == Approx(-1));  // abduction v x n = x cross z
    CHECK(j.axes[2].axis[0] == Approx(1));   // rotation: the distal bone
    // S runs along +x at 8 mm from the axis: moment arm 8 mm about z, 0 about the derived y.
    const auto x = start_positions(ball.b.m);
    CHECK(-runtime::length_rate(ball.b.m, x, ball.strand, j, j.axes[0].axis) == Approx(8));
    CHECK(-runtime::length_rate(ball.b.m, x, ball.strand, derived, derived.axes[0].axis) ==
          Approx(0).margin(1e-12));
  }
  SECTION("bones bent: a declared axis against the bend is turned to agree with u x v") {
    Ball ball(30 * kPi / 180);  // u x v = +z
    ball.b.m.nodes[ball.joint.index()].flexion = {0, 0, -1};
    CHECK(only_joint(ball.b.m).axes[0].axis[2] == Approx(1));
  }
  SECTION("a declared axis along the distal bone is unusable: the derived one is kept") {
    Ball ball(0);
    ball.b.m.nodes[ball.joint.index()].flexion = {1, 0, 0};
    CHECK(only_joint(ball.b.m).axes[0].axis[1] == Approx(1));
  }
}

TEST_CASE("a re-solved posture sweep holds the joint and re-balances a free junction",
          "[runtime][sweep][closed-form]") {
  // A hinge J (axis z) between B -> J and J -> T; two tendons in series from O (proximal,
  // grounded) through the free junction N to I on the distal bone, 8 mm off its axis: at each
  // posture N lies on the straight line O -> I and both strands carry EA (L - 40) / 40 with
  // L = |O - I| (equal EA, rest lengths 20 mm each).
  for (double start_deg : {10.0, 40.0}) {
    const double turn = -start_deg * kPi / 180;  // clockwise: flexion about -z
    Builder b;
    const auto base = b.ground("B", {-60, 0, 0});
    const auto joint = b.node("J", {0, 0, 0}, ir::NodeKind::hinge);
    b.m.nodes.back().axis = {0, 0, 1};
    const auto tip = b.ground("T", {60 * std::cos(turn), 60 * std::sin(turn), 0});
    b.bone("P", base, joint);
    b.bone("D", joint, tip);
    const auto o = b.ground("O", {-30, 8, 0});
    const auto at = [](double t) {
      return ir::Vec3{30 * std::cos(t) - 8 * std::sin(t), 30 * std::sin(t) + 8 * std::cos(t), 0};
    };
    const auto i = b.ground("I", at(turn));
    const auto n = b.node("N", {-10, 8, 0});
    b.tendon("S1", {o, n}, 785, 20);
    const auto s2 = b.tendon("S2", {n, i}, 785, 20);
    b.the_case().mode = ir::ProblemMode::forces;
    const std::optional<ir::CaseId> which(ir::CaseId(0));
    const runtime::CaseResult c = runtime::solve_case(b.m, which);
    REQUIRE(c.report.converged());
    std::vector<ir::Vec3> x;
    for (const auto& r : c.nodes) x.push_back(r.position);
    const auto joints = runtime::find_joints(b.m, x);
    REQUIRE(joints.size() == 1);
    const std::vector<double> flexions = {0.0, 0.3, 0.9, 1.4};
    const auto sweep = runtime::posture_sweep(b.m, c, which, {}, joints[0], flexions);
    REQUIRE(sweep.postures.size() == flexions.size());
    REQUIRE(sweep.strands.size() == 2);
    REQUIRE(sweep.strands[1] == s2);
    for (size_t k = 0; k < flexions.size(); ++k) {
      const runtime::Posture& p = sweep.postures[k];
      INFO("flexion " << flexions[k] << ": " << runtime::to_string(p.report.status));
      REQUIRE(p.held);
      CHECK(p.solved_flexion == Approx(flexions[k]).margin(1e-9));
      const ir::Vec3 want_i = at(-flexions[k]);
      const ir::Vec3 oo = b.m.node(o).position;
      const double L = std::hypot(want_i[0] - oo[0], want_i[1] - oo[1]);
      const double tension = 785 * (L - 40) / 40;
      REQUIRE(p.rows.size() == 2);  // S1 and S2: every strand, S2 alone crossing
      for (const auto& row : p.rows) {
        CHECK(row.tension.value() == Approx(tension).epsilon(1e-9));
        CHECK(row.length == Approx(20 * (1 + tension / 785)).epsilon(1e-9));
        CHECK_FALSE(row.slack);
      }
      CHECK_FALSE(p.rows[0].crosses);
      CHECK(p.rows[1].crosses);
      CHECK(p.rows[0].moment_arm == 0);
    }
  }
}

}  // namespace sinew::test
