// Moment arms and joint torques against closed forms (runtime/arms.hpp, docs/physics.md
// "Moment arms"). Units: mm, N, N mm, rad.
#include "runtime/arms.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "runtime/excursion.hpp"
#include "test/runtime/build.hpp"

namespace sinew::test {
namespace {

constexpr double kPi = std::numbers::pi;

/// A hinge J at the origin (axis z) between a proximal bone along +x into J and a distal bone
/// turned by `turn` (rad, about +z) from the proximal's line; both 60 mm.
struct Hinge {
  Builder b;
  ir::NodeId base, joint, tip;
  explicit Hinge(double turn) {
    base = b.ground("B", {-60, 0, 0});
    joint = b.node("J", {0, 0, 0}, ir::NodeKind::hinge);
    b.m.nodes.back().axis = {0, 0, 1};
    tip = b.ground("T", {60 * std::cos(turn), 60 * std::sin(turn), 0});
    b.bone("P", base, joint);
    b.bone("D", joint, tip);
  }
  ir::Vec3 on_distal(double along, double across, double turn) const {
    return {along * std::cos(turn) - across * std::sin(turn),
            along * std::sin(turn) + across * std::cos(turn), 0};
  }
};

runtime::Joint only_joint(const std::vector<runtime::Joint>& joints) {
  REQUIRE(joints.size() == 1);
  return joints.front();
}

}  // namespace

/// The strand over a fixed pulley of radius R at the hinge: from (-s, R, 0) on the proximal
/// side, over the top of the pulley, to (s, R) in the distal bone's frame, the distal bone
/// turned by -phi (clockwise). Its path is tangent at (0, R) and at the turned (0, R), with
/// straight parts s: L = 2 s + R phi while the chord between the ends cuts the pulley
/// (phi < 360 deg - 4 atan(s / R)). The wrap's side is forced (-1: clockwise about +z, over the
/// top), else beyond a half turn the shortest path would flip to the bottom.
struct Pulley {
  Hinge h;
  ir::NodeId o, i;
  ir::ElementId e;
  Pulley(double R, double s, double phi) : h(-phi) {
    const auto surface = h.b.surface(ir::SurfaceKind::cylinder, {0, 0, 0}, R, {0, 0, 1});
    o = h.b.ground("O", {-s, R, 0});
    i = h.b.ground("I", h.on_distal(s, R, -phi));
    e = h.b.tendon("E", {o, i});
    h.b.m.elements.back().wraps.push_back({0, surface, -1});  // over the top: clockwise
  }
};

TEST_CASE("a strand over a fixed pulley of radius r at a hinge has moment arm r at every angle",
          "[runtime][arms][closed-form]") {
  // The flexion axis is -z (the distal bone turns clockwise) and flexion lengthens the strand
  // on the outside of the bend: r = -dL/dtheta = -R (an extensor).
  for (double R : {3.0, 7.5})
    for (double s : {0.5 * R, R})
      for (double deg : {5.0, 30.0, 60.0, 90.0, 120.0}) {
        Pulley p(R, s, deg * kPi / 180);
        const auto x = start_positions(p.h.b.m);
        const runtime::Joint j = only_joint(runtime::find_joints(p.h.b.m, x));
        REQUIRE(j.axes.size() == 1);
        CHECK(j.axes[0].axis[2] == Approx(-1));
        CHECK(j.node_moves[p.i.index()]);
        CHECK_FALSE(j.node_moves[p.o.index()]);
        CHECK(runtime::crosses(p.h.b.m, x, p.e, j));
        CHECK(runtime::path_length(p.h.b.m, x, p.e) == Approx(2 * s + R * deg * kPi / 180));
        CHECK(-runtime::length_rate(p.h.b.m, x, p.e, j, j.axes[0].axis) ==
              Approx(-R).epsilon(1e-12));
      }
}

TEST_CASE("the excursion of a tendon over a cylinder joint is r times the change of angle",
          "[runtime][arms][closed-form]") {
  const double R = 6;
  const auto length_at = [&](double deg) {
    Pulley p(R, 4, deg * kPi / 180);
    return runtime::path_length(p.h.b.m, start_positions(p.h.b.m), p.e);
  };
  for (double from : {10.0, 40.0})
    for (double to : {50.0, 90.0, 135.0})
      CHECK(length_at(to) - length_at(from) == Approx(R * (to - from) * kPi / 180).epsilon(1e-12));
}

TEST_CASE("a posture sweep over a cylinder joint: excursion R (theta - theta0), arm -R",
          "[runtime][arms][closed-form]") {
  const double R = 6;
  Pulley p(R, 4, 30 * kPi / 180);
  const auto x = start_positions(p.h.b.m);
  const runtime::Joint j = only_joint(runtime::find_joints(p.h.b.m, x));
  CHECK(runtime::flexion_angle(p.h.b.m, x, j) == Approx(30 * kPi / 180));
  std::vector<double> angles;
  for (double deg = 10; deg <= 150; deg += 20) angles.push_back(deg * kPi / 180);
  const auto rows = runtime::excursion_sweep(p.h.b.m, x, j, angles);
  REQUIRE(rows.size() == angles.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    CHECK(rows[k].element == p.e);
    CHECK(rows[k].flexion == angles[k]);
    CHECK(rows[k].length == Approx(8 + R * angles[k]).epsilon(1e-12));
    CHECK(rows[k].excursion == Approx(R * (angles[k] - angles[0])).epsilon(1e-12));
    CHECK(rows[k].moment_arm == Approx(-R).epsilon(1e-12));
  }
}

TEST_CASE("a straight strand inserted at distance d, at angle phi to the bone, has arm d sin phi",
          "[runtime][arms][closed-form]") {
  // Proximal bone along +x into J, distal bone at beta; the strand runs from P = d v (on the
  // distal bone's axis, v its direction) to Q = (-q, 0, 0), an insertion on the proximal bone.
  // phi is the angle at P between P -> J and P -> Q; the strand pulls the distal bone toward
  // the proximal one (flexion): r = +d sin(phi).
  for (double beta_deg : {20.0, 45.0, 80.0})
    for (double d : {10.0, 25.0})
      for (double q : {20.0, 45.0}) {
        const double beta = beta_deg * kPi / 180;
        Hinge h(beta);
        const ir::Vec3 p = {d * std::cos(beta), d * std::sin(beta), 0};
        const auto pn = h.b.ground("Pi", p);
        const auto qn = h.b.node("Q", {-q, 0, 0}, ir::NodeKind::insertion);
        h.b.m.nodes.back().bone = ir::ElementId(0);
        h.b.m.nodes.back().t = 1 - q / 60;
        const auto e = h.b.tendon("S", {qn, pn});
        const auto x = start_positions(h.b.m);
        const runtime::Joint j = only_joint(runtime::find_joints(h.b.m, x));
        const ir::Vec3 to_j = {-p[0], -p[1], 0}, to_q = {-q - p[0], -p[1], 0};
        const double phi =
            std::acos((to_j[0] * to_q[0] + to_j[1] * to_q[1]) / (norm(to_j) * norm(to_q)));
        CHECK(j.axes[0].axis[2] == Approx(1));
        CHECK(-runtime::length_rate(h.b.m, x, e, j, j.axes[0].axis) ==
              Approx(d * std::sin(phi)).epsilon(1e-12));
      }
}

TEST_CASE("the torque at a hinge is the sum of T r, and the distal side balances it",
          "[runtime][arms][closed-form]") {
  // Everything grounded (a fixed posture, as forces mode): two force sources cross the hinge,
  // F1 over the pulley (r1 = -R) and F2 straight to the proximal bone (r2 = d sin phi).
  const double turn = -50 * kPi / 180, R = 5, F1 = 20, F2 = 7;
  Hinge h(turn);
  const auto s = h.b.surface(ir::SurfaceKind::cylinder, {0, 0, 0}, R, {0, 0, 1});
  const auto o = h.b.ground("O", {-R, R, 0});
  const auto i = h.b.ground("I", h.on_distal(R, R, turn));
  h.b.force_muscle("M1", o, i, F1);
  h.b.m.elements.back().wraps.push_back({0, s, -1});
  const auto p = h.b.ground("P2", h.on_distal(30, 0, turn));
  const auto q = h.b.ground("Q2", {-30, -10, 0});
  h.b.force_muscle("M2", q, p, F2);
  h.b.the_case();
  const runtime::CaseResult c = solve(h.b.m, runtime::SolverKind::newton);
  REQUIRE(c.report.converged());
  const runtime::JointMechanics jm =
      runtime::joint_mechanics(h.b.m, c, std::optional<ir::CaseId>(ir::CaseId(0)));
  REQUIRE(jm.joints.size() == 1);
  REQUIRE(jm.moment_arms.size() == 2);
  REQUIRE(jm.torques.size() == 1);
  // r2 about -z: the moment of a unit pull from P2 toward Q2.
  const ir::Vec3 pp = h.on_distal(30, 0, turn), u = sub({-30, -10, 0}, pp);
  const double r2 = -(pp[0] * u[1] - pp[1] * u[0]) / norm(u);
  CHECK(jm.moment_arms[0].moment_arm == Approx(-R));
  CHECK(jm.moment_arms[1].moment_arm == Approx(r2));
  CHECK(jm.torques[0].torque == Approx(F1 * -R + F2 * r2));
  CHECK(jm.torques[0].torque + jm.torques[0].other == Approx(0).margin(1e-9));
}

TEST_CASE("posture mode: a hinged bar held by a strand balances its load about the hinge",
          "[runtime][arms][closed-form]") {
  // Proximal bone grounded, hinge J grounded, distal bar J -> T (T a hinge node about z, so
  // it swings in the plane); load W down at T; a tendon from G above the base holds it.
  Builder b;
  const auto base = b.ground("B", {-60, 0, 0});
  const auto joint = b.ground("J", {0, 0, 0});
  const auto tip = b.node("T", {50, 0, 0}, ir::NodeKind::hinge);
  b.m.nodes.back().axis = {0, 0, 1};
  b.bone("P", base, joint, 1e5);
  b.bone("D", joint, tip, 1e5);
  const auto g = b.ground("G", {-20, 40, 0});
  b.tendon("S", {g, tip}, 2000);
  b.load(tip, {0, -10, 0});
  const runtime::CaseResult c = solve(b.m, runtime::SolverKind::newton);
  INFO(runtime::to_string(c.report.status) << ": " << c.report.detail);
  REQUIRE(c.report.converged());
  const auto jm = runtime::joint_mechanics(b.m, c, std::optional<ir::CaseId>(ir::CaseId(0)));
  REQUIRE(jm.torques.size() == 3);  // a ball joint (J is not a hinge node): three axes
  for (const auto& t : jm.torques) CHECK(t.torque + t.other == Approx(0).margin(1e-6));
  // about the flexion axis the load's moment is W times the tip's lever arm
  const ir::Vec3 xt = c.nodes[tip.index()].position;
  const double flex_z = jm.joints[0].axes[0].axis[2];
  CHECK(std::abs(flex_z) == Approx(1));
  CHECK(jm.torques[0].other == Approx(flex_z * (-10 * xt[0])).epsilon(1e-6));
}

}  // namespace sinew::test
