// Every law's tangent against finite differences of its tension, and its energy's derivative
// against its tension (the Newton solver's line search relies on both).
#include "runtime/laws.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using namespace sinew;
using runtime::PackedLaw;
using Table = std::vector<std::array<double, 2>>;

namespace {

struct LawCase {
  const char* name;
  PackedLaw law;
};

std::vector<LawCase> all_laws(const Table& table) {
  std::vector<LawCase> out;
  auto make = [](ir::LawKind k) {
    PackedLaw l;
    l.kind = k;
    l.ea = 785;
    l.rest_length = 20;
    return l;
  };
  out.push_back({"linear", make(ir::LawKind::linear)});
  out.push_back({"tension_linear", make(ir::LawKind::tension_linear)});
  out.push_back({"length_actuator", make(ir::LawKind::length_actuator)});
  auto toe = make(ir::LawKind::toe_linear);
  toe.p = {0.02, 0.874, 0, 0};
  out.push_back({"toe_linear", toe});
  auto ex = make(ir::LawKind::exponential);
  ex.p = {2.0, 30.0, 0, 0};
  out.push_back({"exponential", ex});
  auto tab = make(ir::LawKind::table);
  tab.table_begin = 0;
  tab.table_end = static_cast<uint32_t>(table.size());
  out.push_back({"table", tab});
  auto fs = make(ir::LawKind::force_source);
  fs.force = 12;
  out.push_back({"force_source", fs});
  auto hill = make(ir::LawKind::hill);
  hill.p = {100, 20, 0.45, 2.0};
  hill.activation = 0.6;
  out.push_back({"hill", hill});
  auto cv = make(ir::LawKind::tension_linear);
  cv.constant_volume = true;
  out.push_back({"tension_linear constant volume", cv});
  auto cvtoe = toe;
  cvtoe.constant_volume = true;
  out.push_back({"toe_linear constant volume", cvtoe});
  return out;
}

}  // namespace

TEST_CASE("law tangents match finite differences", "[runtime][laws]") {
  const Table table = {{0, 0}, {0.01, 2}, {0.03, 10}, {0.06, 40}};
  for (const auto& c : all_laws(table)) {
    CAPTURE(c.name);
    for (double l = 14.3; l < 26; l += 0.37) {
      CAPTURE(l);
      const double h = 1e-6;
      const double fd = (runtime::law_eval(c.law, l + h, table).tension -
                         runtime::law_eval(c.law, l - h, table).tension) /
                        (2 * h);
      const double tangent = runtime::law_eval(c.law, l, table).tangent;
      CHECK(tangent == Approx(fd).epsilon(1e-5).margin(1e-4));
    }
  }
}

TEST_CASE("law energies differentiate to the tension", "[runtime][laws]") {
  const Table table = {{0, 0}, {0.01, 2}, {0.03, 10}, {0.06, 40}};
  for (const auto& c : all_laws(table)) {
    CAPTURE(c.name);
    for (double l = 14.3; l < 26; l += 0.37) {
      CAPTURE(l);
      const double h = 1e-4;
      const double fd =
          (runtime::law_energy(c.law, l + h, table) - runtime::law_energy(c.law, l - h, table)) /
          (2 * h);
      CHECK(runtime::law_eval(c.law, l, table).tension == Approx(fd).epsilon(1e-5).margin(1e-5));
    }
    // W = L0 x integral of T over strain, zero at rest (a force source's W is F l, PHYSICS.md).
    const double at_rest = c.law.kind == ir::LawKind::force_source ? 12 * 20.0 : 0.0;
    CHECK(runtime::law_energy(c.law, c.law.rest_length, table) == Approx(at_rest).margin(1e-12));
  }
}

TEST_CASE("tension-only laws never push; linear pushes", "[runtime][laws]") {
  const Table table = {{0, 0}, {0.05, 10}};
  for (const auto& c : all_laws(table)) {
    CAPTURE(c.name);
    const double t = runtime::law_eval(c.law, 15, table).tension;
    if (c.law.kind == ir::LawKind::linear)
      CHECK(t == Approx(-785 * 0.25));
    else
      CHECK(t >= 0);
  }
}

TEST_CASE("toe_linear is the EXTENSOR.md section 6 law, C1 at 2 %", "[runtime][laws]") {
  // sigma = 16 (exp(0.874 e / 0.02) - 1) / (exp(0.874) - 1) MPa up to 2 %, then 1200 MPa slope.
  const double area = 0.785;  // mm^2
  PackedLaw law;
  law.kind = ir::LawKind::toe_linear;
  law.ea = 1200 * area;
  law.rest_length = 10;
  const Table none;
  const auto at = [&](double e) { return runtime::law_eval(law, 10 * (1 + e), none); };
  CHECK(at(0.02).tension / area == Approx(16).epsilon(1e-3));
  CHECK(at(0.01).tension / area ==
        Approx(16 * (std::exp(0.874 * 0.5) - 1) / (std::exp(0.874) - 1)).epsilon(1e-3));
  CHECK(at(0.03).tension / area == Approx(16 + 1200 * 0.01).epsilon(1e-3));
  CHECK(at(0.02 - 1e-9).tangent == Approx(at(0.02 + 1e-9).tangent).epsilon(1e-3));
  CHECK(at(-0.01).tension == 0);
}

TEST_CASE("constant-volume laws scale EA by L0 / l", "[runtime][laws]") {
  PackedLaw law;
  law.kind = ir::LawKind::tension_linear;
  law.ea = 100;
  law.rest_length = 10;
  law.constant_volume = true;
  const Table none;
  CHECK(runtime::law_eval(law, 12, none).tension == Approx(100 * 0.2 * 10 / 12));
}
