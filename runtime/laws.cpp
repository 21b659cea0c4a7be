#include "runtime/laws.hpp"

#include <algorithm>
#include <cmath>

namespace sinew::runtime {
namespace {

using ir::LawKind;
using Table = std::span<const std::array<double, 2>>;

/// Tension and d tension / d strain of the law without the constant-volume factor.
struct StrainValue {
  double tension = 0;  ///< N
  double slope = 0;    ///< dT/de, N
};

StrainValue toe_linear(const PackedLaw& law, double e) {
  if (e < 0) return {};
  const double e_t = law.p[0] > 0 ? law.p[0] : kDefaultToeStrain;
  const double c = law.p[1] > 0 ? law.p[1] : kDefaultToeShape;
  // C1 at e_t: the toe's end slope equals EA, which fixes the toe's end tension T_t.
  const double t_t = law.ea * e_t * (std::exp(c) - 1) / (c * std::exp(c));
  if (e > e_t) return {t_t + law.ea * (e - e_t), law.ea};
  const double scale = t_t / (std::exp(c) - 1);
  return {scale * (std::exp(c * e / e_t) - 1), scale * c / e_t * std::exp(c * e / e_t)};
}

StrainValue table_law(Table table, double e) {
  if (table.empty() || e <= table.front()[0]) return {};
  for (size_t i = 1; i < table.size(); ++i) {
    if (e <= table[i][0]) {
      const double de = table[i][0] - table[i - 1][0];
      const double slope = de > 0 ? (table[i][1] - table[i - 1][1]) / de : 0;
      return {table[i - 1][1] + slope * (e - table[i - 1][0]), slope};
    }
  }
  // Beyond the last point: continue with the last segment's slope (a single point: constant).
  const size_t n = table.size();
  const double de = n > 1 ? table[n - 1][0] - table[n - 2][0] : 0;
  const double slope = de > 0 ? (table[n - 1][1] - table[n - 2][1]) / de : 0;
  return {table[n - 1][1] + slope * (e - table[n - 1][0]), slope};
}

/// Hill-type quasi-static muscle in length: active Gaussian force-length times activation,
/// plus a quadratic passive force beyond the optimal length. Returns T (N) and dT/dl (N/mm).
LawValue hill(const PackedLaw& law, double l) {
  const double f_max = law.p[0], l_opt = law.p[1] > 0 ? law.p[1] : law.rest_length;
  const double width = law.p[2] > 0 ? law.p[2] : 0.5, k_passive = law.p[3];
  if (l_opt <= 0) return {};
  const double x = (l / l_opt - 1) / width;
  const double active = law.activation * f_max * std::exp(-x * x);
  const double d_active = active * (-2 * x) / (width * l_opt);
  double passive = 0, d_passive = 0;
  if (l > l_opt) {
    const double s = l / l_opt - 1;
    passive = k_passive * f_max * s * s;
    d_passive = 2 * k_passive * f_max * s / l_opt;
  }
  return {active + passive, d_active + d_passive};
}

StrainValue strain_law(const PackedLaw& law, double e, Table table) {
  switch (law.kind) {
    case LawKind::linear:
      return {law.ea * e, law.ea};
    case LawKind::tension_linear:
    case LawKind::length_actuator:
      // At e = 0 exactly the tangent is the taut one: a straight unstressed strand is stiff
      // along its line (the Newton solver relies on it at the start).
      return e >= 0 ? StrainValue{law.ea * e, law.ea} : StrainValue{};
    case LawKind::toe_linear:
      return toe_linear(law, e);
    case LawKind::exponential: {
      if (e < 0) return {};
      const double ex = std::exp(law.p[1] * e);
      return {law.p[0] * (ex - 1), law.p[0] * law.p[1] * ex};
    }
    case LawKind::table:
      return table_law(table, e);
    case LawKind::force_source:
    case LawKind::hill:
      return {};
  }
  return {};
}

/// Strains where a law's tension has a kink; quadrature splits there.
int breakpoints(const PackedLaw& law, Table table, std::array<double, 8>& out) {
  int n = 0;
  out[n++] = 0;
  if (law.kind == LawKind::toe_linear) out[n++] = law.p[0] > 0 ? law.p[0] : kDefaultToeStrain;
  if (law.kind == LawKind::table)
    for (size_t i = 0; i < table.size() && n < 8; ++i) out[n++] = table[i][0];
  return n;
}

/// 5-point Gauss-Legendre integral of T over [a, b] (mm), split in pieces of at most L0 / 10.
double integrate(const PackedLaw& law, double a, double b, Table table) {
  static constexpr std::array<double, 5> kX = {0, -0.5384693101056831, 0.5384693101056831,
                                               -0.9061798459386640, 0.9061798459386640};
  static constexpr std::array<double, 5> kW = {0.5688888888888889, 0.4786286704993665,
                                               0.4786286704993665, 0.2369268850561891,
                                               0.2369268850561891};
  const double max_piece = std::max(law.rest_length * 0.1, 1e-6);
  const int pieces = std::clamp(static_cast<int>(std::ceil(std::abs(b - a) / max_piece)), 1, 64);
  const double h = (b - a) / pieces;
  double sum = 0;
  for (int k = 0; k < pieces; ++k) {
    const double mid = a + (k + 0.5) * h;
    for (size_t i = 0; i < kX.size(); ++i)
      sum += kW[i] * law_eval(law, mid + 0.5 * h * kX[i], table).tension;
  }
  return sum * 0.5 * h;
}

}  // namespace

LawValue law_eval(const PackedLaw& law, double l, Table table) {
  if (law.kind == LawKind::force_source) return {law.force, 0};
  if (law.kind == LawKind::hill) return hill(law, l);
  const double l0 = law.rest_length;
  if (l0 <= 0) return {};
  const StrainValue v = strain_law(law, (l - l0) / l0, table);
  if (!law.constant_volume || l <= 0) return {v.tension, v.slope / l0};
  // Constant volume: the cross-section, hence EA, scales by L0 / l.
  const double f = l0 / l;
  return {v.tension * f, v.slope / l0 * f - v.tension * f / l};
}

double law_energy(const PackedLaw& law, double l, Table table) {
  if (law.kind == LawKind::force_source) return law.force * l;
  const double l0 = law.rest_length;
  if (!law.constant_volume && l0 > 0) {  // the common laws in closed form: EA d^2 / (2 L0)
    const double d = l - l0;
    if (law.kind == LawKind::linear) return 0.5 * law.ea * d * d / l0;
    if (law.kind == LawKind::tension_linear || law.kind == LawKind::length_actuator)
      return d > 0 ? 0.5 * law.ea * d * d / l0 : 0;
  }
  std::array<double, 8> kinks{};
  const int n = breakpoints(law, table, kinks);
  std::sort(kinks.begin(), kinks.begin() + n);
  // Integrate from L0 to l, stopping at every kink strictly between them.
  double energy = 0, from = l0;
  const double dir = l >= l0 ? 1 : -1;
  for (int i = dir > 0 ? 0 : n - 1; i >= 0 && i < n; i += static_cast<int>(dir)) {
    const double at = l0 * (1 + kinks[static_cast<size_t>(i)]);
    if ((at - from) * dir > 0 && (l - at) * dir > 0) {
      energy += integrate(law, from, at, table);
      from = at;
    }
  }
  return energy + integrate(law, from, l, table);
}

}  // namespace sinew::runtime
