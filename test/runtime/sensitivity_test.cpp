// Sensitivities by the implicit function theorem (runtime/sensitivity.hpp): the V-cable's
// tension against the closed-form derivatives in the load and the modulus, and every
// derivative of wrapped models (sphere, cylinder) against central differences of full
// re-solves.
#include "runtime/sensitivity.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>

#include "runtime/packed.hpp"
#include "test/runtime/build.hpp"

namespace sinew::test {
namespace {

constexpr double kPi = std::numbers::pi;

/// An element whose EA comes from its modulus (E pi r^2), as the frontend writes it.
void by_modulus(ir::Model& m, ir::ElementId e) {
  ir::Element& el = m.elements[e.index()];
  el.modulus = el.law.ea / (kPi * el.radius * el.radius);
  el.law.ea = 0;
}

/// Grounded A, B at (-+d, 0, 0), free M below, strands of modulus E (r = 0.5 mm) and rest
/// length L0, a load (0, 0, -w) on M.
ir::Model v_cable(double d, double l0, double ea, double w) {
  Builder b;
  auto a = b.ground("A", {-d, 0, 0});
  auto c = b.ground("B", {d, 0, 0});
  auto m = b.node("M", {0, 0, -20});
  by_modulus(b.m, b.tendon("left", {a, m}, ea, l0));
  by_modulus(b.m, b.tendon("right", {m, c}, ea, l0));
  b.load(m, {0, 0, -w});
  return b.m;
}

runtime::SolverOptions tight() {
  runtime::SolverOptions o;
  o.tolerance = 1e-12;
  return o;
}

runtime::SensitivityReport sens_of(const ir::Model& m) {
  const runtime::CaseResult r = solve(m, runtime::SolverKind::newton, tight());
  REQUIRE(r.report.converged());
  const runtime::Model packed = runtime::lower(m, ir::CaseId(0));
  return runtime::sensitivities(m, packed, r, runtime::input_parameters(m, packed));
}

const runtime::Sensitivity& row(const runtime::SensitivityReport& s, const std::string& out,
                                const std::string& param) {
  for (const auto& r : s.rows)
    if (r.output == out && r.parameter == param) return r;
  FAIL("no row " << out << " / " << param);
  return s.rows.front();
}

}  // namespace

TEST_CASE("V-cable: dT/dW and dT/dE against the closed form", "[runtime][sensitivity]") {
  const double d = 30, l0 = 40, ea = 785, w = 20, r = 0.5;
  const ir::Model m = v_cable(d, l0, ea, w);
  const auto s = sens_of(m);
  REQUIRE(s.note.empty());
  // Equilibrium 2 T z / l = w with T = EA (l - L0) / L0, l = hypot(d, z): g(z) = 2 T z / l.
  const runtime::CaseResult res = solve(m, runtime::SolverKind::newton, tight());
  const double z = -res.nodes[2].position[2], l = std::hypot(d, z);
  const double t = ea * (l - l0) / l0;
  const double dg_dz = 2 * (ea / l0 * z * z / (l * l) + t * d * d / (l * l * l));
  const double dz_dw = 1 / dg_dz;
  const double dt_dw = ea / l0 * z / l * dz_dw;
  const double dg_dea = 2 * (l - l0) / l0 * z / l;
  const double dt_dea = (l - l0) / l0 + ea / l0 * z / l * (-dg_dea / dg_dz);
  // The load is (0, 0, -w): d/d(load z) = -d/dw. Both strands' moduli together: dT/dE.
  const auto& by_load = row(s, "tension:left", "load:M.z");
  REQUIRE(by_load.derivative);
  CHECK(*by_load.derivative == Approx(-dt_dw).epsilon(1e-8));
  CHECK(by_load.unit == "N/N");
  CHECK(*by_load.elasticity == Approx(-dt_dw * -w / t).epsilon(1e-8));
  const double dt_de = (*row(s, "tension:left", "modulus:left").derivative +
                        *row(s, "tension:left", "modulus:right").derivative);
  CHECK(dt_de == Approx(dt_dea * kPi * r * r).epsilon(1e-8));
  CHECK(row(s, "tension:left", "modulus:left").unit == "N/N/mm^2");
  CHECK(*row(s, "position:M.z", "load:M.z").derivative == Approx(dz_dw).epsilon(1e-8));
  // The x component of the load is 0: no elasticity, a derivative all the same.
  CHECK_FALSE(row(s, "tension:left", "load:M.x").elasticity);
  CHECK(row(s, "tension:left", "load:M.x").derivative);
}

namespace {

/// A node M hung from A (over surface `kind`), B, C and D, loaded (0, 0, -10) and pulled by
/// a force-source muscle; every strand by modulus.
ir::Model wrapped(ir::SurfaceKind kind) {
  Builder b;
  auto a = b.ground("A", {-40, 0, 0});
  auto bb = b.ground("B", {40, 0, 0});
  auto c = b.ground("C", {0, 20, 10});
  auto dd = b.ground("D", {0, -20, 10});
  auto g = b.ground("G", {10, 5, -80});
  auto m = b.node("M", {0, 0, -10});
  auto s = b.surface(kind, {-20, 0, -2}, 5, {0, 1, 0});
  auto am = b.tendon("AM", {a, m}, 785, 38);
  b.m.elements[am.index()].wraps.push_back({0, s, 0});
  for (auto e : {am, b.tendon("BM", {bb, m}, 600, 38), b.tendon("CM", {c, m}, 900, 20),
                 b.tendon("DM", {dd, m}, 500, 21)})
    by_modulus(b.m, e);
  b.force_muscle("pull", m, g, 4);
  b.load(m, {0, 0, -10});
  return b.m;
}

/// The IR with input `name` (force:, modulus:, load:) changed by delta.
ir::Model changed(ir::Model m, const std::string& name, double delta) {
  const auto colon = name.find(':');
  const std::string kind = name.substr(0, colon), what = name.substr(colon + 1);
  if (kind == "load") {
    const auto dot = what.find('.');
    const auto node = *m.find_node(what.substr(0, dot));
    const int axis = what[dot + 1] - 'x';
    ir::Vec3 f{};
    f[static_cast<size_t>(axis)] = delta;
    m.cases[0].loads.push_back({node, f});
  } else if (kind == "modulus") {
    m.elements[m.find_element(what)->index()].modulus += delta;
  } else {
    m.elements[m.find_element(what)->index()].law.params[0] += delta;
  }
  return m;
}

/// The outputs of a full solve, by the names sensitivity rows use.
std::map<std::string, double> outputs(const ir::Model& m) {
  const runtime::CaseResult r = solve(m, runtime::SolverKind::newton, tight());
  REQUIRE(r.report.converged());
  std::map<std::string, double> out;
  for (size_t e = 0; e < m.elements.size(); ++e)
    out["tension:" + m.elements[e].name] = r.elements[e].tension;
  const char* axis[] = {"x", "y", "z"};
  for (size_t i = 0; i < m.nodes.size(); ++i)
    for (size_t a = 0; a < 3; ++a) {
      out["position:" + m.nodes[i].name + "." + axis[a]] = r.nodes[i].position[a];
      if (r.nodes[i].reaction)
        out["reaction:" + m.nodes[i].name + "." + axis[a]] = (*r.nodes[i].reaction)[a];
    }
  return out;
}

/// Every row against (y(p + h) - y(p - h)) / 2h of full re-solves: within 1e-6 of the
/// derivative, or of 1e-6 of the largest derivative of that output (a zero by symmetry).
void check_against_resolves(const ir::Model& m) {
  const auto s = sens_of(m);
  REQUIRE(s.note.empty());
  std::map<std::string, double> largest;
  for (const auto& r : s.rows)
    largest[r.output] = std::max(largest[r.output], std::abs(*r.derivative));
  std::map<std::string, std::map<std::string, double>> fd;
  for (const auto& r : s.rows) {
    if (!fd.count(r.parameter)) {
      const double h = 1e-4 * std::max(std::abs(r.parameter_value), 1.0);
      const auto plus = outputs(changed(m, r.parameter, h));
      const auto minus = outputs(changed(m, r.parameter, -h));
      for (const auto& [name, v] : plus) fd[r.parameter][name] = (v - minus.at(name)) / (2 * h);
    }
    INFO(r.output << " / " << r.parameter);
    REQUIRE(r.derivative);
    CHECK(std::abs(*r.derivative - fd[r.parameter].at(r.output)) <=
          1e-6 * std::max(std::abs(*r.derivative), largest[r.output]) + 1e-12);
  }
}

}  // namespace

TEST_CASE("sensitivities over a sphere and a cylinder match re-solves", "[runtime][sensitivity]") {
  for (auto kind : {ir::SurfaceKind::sphere, ir::SurfaceKind::cylinder}) {
    const ir::Model m = wrapped(kind);
    const auto r = solve(m, runtime::SolverKind::newton, tight());
    REQUIRE(r.report.converged());
    REQUIRE(r.wraps.size() == 1);
    CHECK(r.wraps[0].in_contact);  // the derivative goes through the wrapped path
    check_against_resolves(m);
  }
}

TEST_CASE("sensitivities of a node pressed on a sphere match re-solves", "[runtime][sensitivity]") {
  // M lies on the sphere, pushed on it by its load and held sideways by four strands: the
  // contact's normal force is an unknown of the derivative, its gap an equation.
  Builder b;
  auto m = b.node("M", {0, 0, 0});
  auto s = b.surface(ir::SurfaceKind::sphere, {0, 0, -10}, 10);
  b.m.nodes[m.index()].contacts.push_back(s);
  const ir::Vec3 ends[] = {{-30, 0, -2}, {30, 0, -2}, {0, 30, -2}, {0, -30, -2}};
  const double ea[] = {785, 600, 900, 500};
  for (int i = 0; i < 4; ++i)
    by_modulus(b.m, b.tendon("S" + std::to_string(i),
                             {b.ground("G" + std::to_string(i), ends[i]), m}, ea[i], 28));
  b.load(m, {1, 0.5, -10});
  const auto r = solve(b.m, runtime::SolverKind::newton, tight());
  REQUIRE(r.report.converged());
  REQUIRE(r.nodes[m.index()].contact);
  CHECK(norm(*r.nodes[m.index()].contact) > 1);  // pressed on, not just touching
  check_against_resolves(b.m);
}

TEST_CASE("no sensitivities without an equilibrium", "[runtime][sensitivity]") {
  // Not converged: a note, no rows.
  ir::Model m = v_cable(30, 40, 785, 20);
  runtime::SolverOptions o = tight();
  o.max_iterations = 1;
  const runtime::CaseResult r = solve(m, runtime::SolverKind::newton, o);
  REQUIRE_FALSE(r.report.converged());
  const runtime::Model packed = runtime::lower(m, ir::CaseId(0));
  const auto s = runtime::sensitivities(m, packed, r, runtime::input_parameters(m, packed));
  CHECK_FALSE(s.note.empty());
  CHECK(s.rows.empty());
}

}  // namespace sinew::test
