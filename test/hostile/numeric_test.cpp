// Numerical hostility through the whole pipeline: each input ends in a clear diagnostic (an
// error with a code and a source span) or in a correct, finite result; never a NaN, an
// infinity, a crash, or a "converged" claim for a load that has no equilibrium.
#include <catch2/catch.hpp>
#include <cmath>

#include "test/hostile/pipeline.hpp"

using sinew::hostile::all_finite;
using sinew::hostile::Outcome;
using sinew::hostile::run_text;

namespace {

// A V of two 0.5 mm tendons (modulus K Pa) from anchors A, B to the free junction C, pulled
// down along -y by a force-source muscle of 10 N to the grounded origin M (a long, straight
// pull: its direction hardly changes as C moves). The tendons start exactly at rest length.
std::string v_model(const std::string& modulus_pa) {
  return "A = JOINT -30 0 0 1 /GROUNDED\n"
         "B = JOINT 30 0 0 1 /GROUNDED\n"
         "C = JOINT 0 -40 0 1\n"
         "M = JOINT 0 -100000 0 1 /GROUNDED\n"
         "AC = TENDON A C 50 " +
         modulus_pa +
         " 0.5\n"
         "BC = TENDON B C 50 " +
         modulus_pa +
         " 0.5\n"
         "CM = MUSCLE C M 99960 1e9 0.5 law=force_source(10 N)\n";
}

/// Every solve returned finite numbers.
void require_finite(const Outcome& o) {
  for (const auto& r : o.newton) CHECK(all_finite(r));
  for (const auto& r : o.relax) CHECK(all_finite(r));
}

}  // namespace

TEST_CASE("a zero rest length is a diagnostic with a span", "[hostile]") {
  Outcome o;
  run_text(o,
           "A = JOINT 0 0 0 1 /GROUNDED\n"
           "B = JOINT 10 0 0 1\n"
           "C = JOINT 20 0 0 1 /GROUNDED\n"
           "AB = TENDON A B 0 1e9 0.5\n"
           "BC = TENDON B C 10 1e9 0.5\n");
  INFO(o.text());
  // Either rejected (an error) or accepted with the zero-rest-length lint; never a NaN.
  CHECK((o.diags.has_errors() || o.diags.warning_count() > 0));
  CHECK(o.errors_have_spans());
  require_finite(o);
}

TEST_CASE("coincident nodes joined by a strand reach the statics answer", "[hostile]") {
  // B starts exactly on A (AB has length 0, no direction). C pulls B out along +x; at
  // equilibrium AB (L0 = 5) and BC (L0 = 10), same EA, carry equal tension:
  // EA (x - 5) / 5 = EA (10 - x) / 10  =>  x = 20/3 mm, T = EA / 3.
  Outcome o;
  run_text(o,
           "A = JOINT 0 0 0 1 /GROUNDED\n"
           "B = JOINT 0 0 0 1\n"
           "C = JOINT 20 0 0 1 /GROUNDED\n"
           "AB = TENDON A B 5 1e9 0.5\n"
           "BC = TENDON B C 10 1e9 0.5\n");
  INFO(o.text());
  require_finite(o);
  if (!o.model) {
    CHECK(o.diags.has_errors());  // a rejection must say why
    return;
  }
  const double ea = 1e3 * M_PI * 0.25;  // N: 1e9 Pa = 1e3 N/mm^2, r = 0.5 mm
  for (const auto* results : {&o.newton, &o.relax}) {
    REQUIRE(results->size() == 1);
    const auto& r = results->front();
    INFO(sinew::runtime::to_string(r.report.solver) << " " << r.report.detail);
    if (!r.report.converged()) continue;  // a reported failure is honest; a wrong answer is not
    CHECK(r.nodes[1].position[0] == Approx(20.0 / 3).margin(0.01));
    CHECK(r.elements[0].tension == Approx(ea / 3).epsilon(0.01));
  }
  CHECK(o.newton.front().report.converged());
}

TEST_CASE("a huge modulus (1e30 Pa) gives the inextensible statics", "[hostile]") {
  // EA ~ 8e23 N: the strain that carries 6.25 N is ~1e-23, far below what the positions
  // resolve (~1e-16), so newton corrects the tensions by the step the positions cannot take.
  Outcome o;
  run_text(o, v_model("1e30"));
  INFO(o.text());
  require_finite(o);
  REQUIRE(o.model);
  // Inextensible V: each tendon carries F / (2 cos a), cos a = 40 / 50.
  const double expected = 10.0 / (2 * 0.8);
  const auto& r = o.newton.front();
  INFO(r.report.detail);
  REQUIRE(r.report.converged());
  CHECK(r.report.residual < 1e-9);
  CHECK(r.elements[0].tension == Approx(expected).epsilon(1e-9));
  CHECK(r.elements[1].tension == Approx(expected).epsilon(1e-9));
  CHECK(r.elements[2].tension == Approx(10).epsilon(1e-12));  // the force source
  CHECK(std::abs(r.nodes[2].position[1] + 40) < 1e-12);       // C does not move (mm)
}

TEST_CASE("a load nothing holds next to a huge modulus is still no equilibrium", "[hostile]") {
  // The same V, plus a node D pulled by a 1 N force source that nothing else holds: the
  // rounding floor at C is ~1e8 N, but D's is ~1e-15 N: never a "converged".
  Outcome o;
  run_text(o, v_model("1e30") +
                  "D = JOINT 0 -60 0 1\n"
                  "N = JOINT 0 -70 0 1 /GROUNDED\n"
                  "DN = MUSCLE D N 5 1e9 0.5 law=force_source(1 N)\n");
  INFO(o.text());
  require_finite(o);
  REQUIRE(o.model);
  const auto& r = o.newton.front();
  INFO(r.report.detail);
  CHECK_FALSE(r.report.converged());
}

TEST_CASE("a tiny modulus (1e-30 Pa) is a finite result or a diagnostic", "[hostile]") {
  Outcome o;
  run_text(o, v_model("1e-30"));
  INFO(o.text());
  require_finite(o);
  REQUIRE(o.model);
  for (const auto* results : {&o.newton, &o.relax}) {
    const auto& r = results->front();
    INFO(sinew::runtime::to_string(r.report.solver) << " " << r.report.detail);
    // EA ~ 8e-37 N: 10 N would need strains of ~1e37. A "converged" answer must balance C.
    if (r.report.converged()) {
      const double fy = r.elements[0].tension + r.elements[1].tension;
      CHECK(std::isfinite(fy));
      CHECK(r.report.residual <= 0.25);
    }
  }
}

TEST_CASE("a free node pulled by a force source with nothing holding it does not converge",
          "[hostile]") {
  Outcome o;
  run_text(o,
           "C = JOINT 0 0 0 1\n"
           "M = JOINT 0 -50 0 1 /GROUNDED\n"
           "CM = MUSCLE C M 40 1e9 0.5 law=force_source(10 N)\n");
  INFO(o.text());
  require_finite(o);
  if (!o.model) {
    CHECK(o.diags.has_errors());
    return;
  }
  for (const auto* results : {&o.newton, &o.relax}) {
    const auto& r = results->front();
    INFO(sinew::runtime::to_string(r.report.solver) << " " << r.report.detail);
    CHECK_FALSE(r.report.converged());
  }
}

TEST_CASE("NaN and infinite values from --set are diagnostics", "[hostile]") {
  const std::string model =
      "param len = 50 mm\n"
      "A = JOINT 0 0 0 1 /GROUNDED\n"
      "B = JOINT 60 0 0 1 /GROUNDED\n"
      "AB = TENDON A B len 1e9 0.5\n";
  for (const std::string value : {"nan", "NaN mm", "inf", "-inf", "infinity", "1e999", "1e999 mm",
                                  "1e308 * 10 mm", "0 / 0 mm", "sqrt(-1) mm"}) {
    Outcome o;
    run_text(o, model, {{"len", value}});
    INFO(value << "\n" << o.text());
    CHECK(o.diags.has_errors());
    CHECK_FALSE(o.model);
    CHECK(o.errors_have_spans());
  }
  Outcome fine;
  run_text(fine, model, {{"len", "55 mm"}});
  INFO(fine.text());
  CHECK_FALSE(fine.diags.has_errors());
}

TEST_CASE("non-finite arithmetic in the source is a diagnostic", "[hostile]") {
  for (const std::string expr :
       {"1e308 * 10", "0 / 0", "1 / 0", "sqrt(-1)", "log(0)", "exp(1000)", "acos(2)"}) {
    Outcome o;
    run_text(o, "let x = " + expr + "\nA = JOINT x 0 0 1 /GROUNDED\n");
    INFO(expr << "\n" << o.text());
    CHECK(o.diags.has_errors());
    CHECK(o.errors_have_spans());
  }
}

namespace {

/// Independent statics: the net force (N) on node `n` from the tensions the solver reported,
/// along each two-node element's current direction. An element that carries tension at zero
/// length has no direction: it cannot be part of an equilibrium, so that is reported as
/// unbalanced (infinite).
double net_force(const sinew::ir::Model& m, const sinew::runtime::CaseResult& r, size_t n) {
  sinew::ir::Vec3 f{};
  for (size_t e = 0; e < m.elements.size(); ++e) {
    const auto& path = m.elements[e].path;
    if (path.size() != 2 || (path[0].index() != n && path[1].index() != n)) continue;
    const size_t other = path[0].index() == n ? path[1].index() : path[0].index();
    sinew::ir::Vec3 d{};
    double len = 0;
    for (size_t k = 0; k < 3; ++k) {
      d[k] = r.nodes[other].position[k] - r.nodes[n].position[k];
      len += d[k] * d[k];
    }
    len = std::sqrt(len);
    if (std::abs(r.elements[e].tension) > 0 && len < 1e-9) return INFINITY;
    for (size_t k = 0; k < 3; ++k) f[k] += r.elements[e].tension * d[k] / len;
  }
  return std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
}

}  // namespace

// With tendons of EA ~ 8e-37 N the force-source muscle drags C onto its grounded origin M,
// where the muscle's segment has zero length and its 10 N pull no direction. By statics there is
// no equilibrium (the tendons would need strains of ~1e37), so "converged" would be a lie: newton
// must report that it did not reach one, at C, with the unbalanced 10 N (it used to claim
// "converged", residual 3e-33 N, until 2026-12-15).
TEST_CASE("tiny modulus: a pull collapsed to zero length is no equilibrium", "[hostile]") {
  Outcome o;
  run_text(o, v_model("1e-30"));
  REQUIRE(o.model);
  const auto& r = o.newton.front();
  INFO(sinew::runtime::to_string(r.report.status) << ": " << r.report.detail);
  if (r.report.converged()) {  // only a balance by independent statics would be honest
    CHECK(net_force(*o.model, r, 2) <= 0.25);
    return;
  }
  CHECK(r.report.status == sinew::runtime::Status::diverged);
  CHECK(r.report.worst_node.value == 2);  // C
  CHECK(r.report.residual == Approx(10).epsilon(1e-6));
  CHECK(r.report.detail.find("`CM`") != std::string::npos);
  CHECK(r.report.detail.find("zero length") != std::string::npos);
}

TEST_CASE("coincident nodes: the converged answer balances B by independent statics", "[hostile]") {
  Outcome o;
  run_text(o,
           "A = JOINT 0 0 0 1 /GROUNDED\n"
           "B = JOINT 0 0 0 1\n"
           "C = JOINT 20 0 0 1 /GROUNDED\n"
           "AB = TENDON A B 5 1e9 0.5\n"
           "BC = TENDON B C 10 1e9 0.5\n");
  REQUIRE(o.model);
  for (const auto* results : {&o.newton, &o.relax}) {
    const auto& r = results->front();
    if (r.report.converged()) CHECK(net_force(*o.model, r, 1) <= 0.25);
  }
}
