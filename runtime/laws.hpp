// Constitutive laws of elements: tension T (N) as a function of the element's current path
// length l (mm), its tangent dT/dl (N/mm) and its energy W(l) = integral of T from L0 to l (N mm).
// Strain e = (l - L0) / L0. All laws are evaluated through one function per quantity so the
// solvers never branch on the law kind themselves.
#pragma once
#include <array>
#include <cstdint>
#include <span>

#include "ir/model.hpp"

namespace sinew::runtime {

/// One element's law, packed and with the case's settings already applied.
struct PackedLaw {
  ir::LawKind kind = ir::LawKind::tension_linear;
  double ea = 0;                            ///< N per unit strain (linear part)
  double rest_length = 0;                   ///< L0, mm (after the case's length actuator setting)
  std::array<double, 4> p{};                ///< law parameters, see law_tension() for each kind
  double force = 0;                         ///< force_source: the case's force, N
  double activation = 1;                    ///< hill: activation 0..1
  uint32_t table_begin = 0, table_end = 0;  ///< table law: range in the model's table points
  bool constant_volume = false;  ///< EA-based laws scale by L0 / l (radius r0 sqrt(L0 / l))
};

struct LawValue {
  double tension = 0;  ///< N
  double tangent = 0;  ///< dT/dl, N/mm
};

/// Tension and tangent at length `l` (mm). `table` holds (strain, tension N) points.
LawValue law_eval(const PackedLaw& law, double l, std::span<const std::array<double, 2>> table);

/// Energy W(l) = integral of T(s) ds from L0 to l, N mm (force_source: F l).
double law_energy(const PackedLaw& law, double l, std::span<const std::array<double, 2>> table);

/// True when the law may carry compression (only `linear`, i.e. bones).
inline bool law_compresses(ir::LawKind k) { return k == ir::LawKind::linear; }

/// Default toe parameters of EXTENSOR.md section 6: toe strain 2 %, shape 0.874.
inline constexpr double kDefaultToeStrain = 0.02;
inline constexpr double kDefaultToeShape = 0.874;

}  // namespace sinew::runtime
