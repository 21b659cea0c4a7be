// W1019: a value far outside anything a tendon network holds, the trace of a unit slip that
// the dimensions cannot catch: a modulus in Pa where GPa was meant (`1` is 1 Pa, so the strand
// carries nothing), a strand radius in um read as mm, a rest length in um or m read as mm.
#include <fmt/format.h>

#include "lint/rules.hpp"

namespace sinew::lint {
namespace {

constexpr double kMinModulus = 1.0;         ///< N/mm^2 (1 MPa); tendon ~1 GPa, muscle ~1-10 MPa
constexpr double kMaxStrandRadius = 50.0;   ///< mm; a human tendon's is 0.5-5 mm
constexpr double kMaxRestLength = 10000.0;  ///< mm (10 m)

bool uses_modulus(ir::LawKind k) {
  return k == ir::LawKind::linear || k == ir::LawKind::tension_linear ||
         k == ir::LawKind::length_actuator || k == ir::LawKind::toe_linear;
}

Finding finding(const ir::Element& e, size_t i, std::string message, std::string label,
                std::string help) {
  return {.code = support::Code::lint_implausible_magnitude,
          .where = e.prov,
          .message = std::string(ir::to_string(e.kind)) + " " + quoted(e.name, i) + " " +
                     std::move(message),
          .label = std::move(label),
          .notes = {"values this far from a finger's are most often a unit left out or mistyped"},
          .help = std::move(help)};
}

}  // namespace

void check_implausible_magnitudes(Context& cx) {
  const ir::Model& m = cx.model();
  for (size_t i = 0; i < m.elements.size(); ++i) {
    const ir::Element& e = m.elements[i];
    if (uses_modulus(e.law.kind) && e.modulus < kMinModulus)
      cx.report(finding(e, i, fmt::format("has a modulus of {:.3g} Pa", e.modulus * 1e6),
                        "modulus under 1 MPa",
                        "a bare modulus is read in Pa: write its unit (`1 GPa`, `10 MPa`)"));
    if (e.kind != ir::ElementKind::bone && e.radius > kMaxStrandRadius)
      cx.report(finding(e, i, fmt::format("has a radius of {:.4g} mm", e.radius),
                        "radius over 50 mm",
                        "a bare radius is read in mm: was it in um, or a diameter in another "
                        "unit? (`0.5 mm`)"));
    if (e.rest_length > kMaxRestLength)
      cx.report(finding(e, i, fmt::format("has a rest length of {:.4g} m", e.rest_length / 1000),
                        "rest length over 10 m",
                        "a bare length is read in mm: write its unit (`40 mm`)"));
  }
}

}  // namespace sinew::lint
