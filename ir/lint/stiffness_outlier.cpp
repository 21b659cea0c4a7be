// W1014: an element whose axial stiffness EA (N) is 100 times or more away from the median of
// its neighbours' (elements sharing a node, of the same class: bones with bones, strands with
// strands) is most likely a unit slip: a modulus in Pa for MPa, a radius in m for mm.
// Force-source muscles have no stiffness and are skipped.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ir/lint/rules.hpp"

namespace sinew::lint {
namespace {

constexpr double kOrders = 2.0;  // log10 of the factor that counts as an outlier

bool has_stiffness(const ir::Element& e) {
  return e.law.kind != ir::LawKind::force_source && axial_stiffness(e) > 0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

}  // namespace

void check_stiffness_outliers(Context& cx) {
  const ir::Model& m = cx.model();
  for (size_t i = 0; i < m.elements.size(); ++i) {
    const ir::Element& e = m.elements[i];
    if (!has_stiffness(e)) continue;
    bool bone = e.kind == ir::ElementKind::bone;
    std::vector<size_t> seen;
    std::vector<double> logs;
    for (ir::NodeId n : e.path) {
      for (ir::ElementId o : cx.elements_at(n)) {
        if (o.index() == i || std::find(seen.begin(), seen.end(), o.index()) != seen.end())
          continue;
        seen.push_back(o.index());
        const ir::Element& other = m.element(o);
        if (!has_stiffness(other) || (other.kind == ir::ElementKind::bone) != bone) continue;
        logs.push_back(std::log10(axial_stiffness(other)));
      }
    }
    if (logs.size() < 2) continue;  // one neighbour cannot say which of the two is off
    double typical = median(logs);
    double mine = std::log10(axial_stiffness(e));
    if (std::abs(mine - typical) < kOrders) continue;
    cx.report(
        {.code = support::Code::lint_stiffness_outlier,
         .where = e.prov,
         .message = fmt::format("{} {} is {:.1f} orders of magnitude {} than its neighbours",
                                ir::to_string(e.kind), quoted(e.name, i), std::abs(mine - typical),
                                mine > typical ? "stiffer" : "softer"),
         .label = fmt::format("EA = {:.3g} N", axial_stiffness(e)),
         .notes = {fmt::format("the median EA of the {} elements that share a node with it "
                               "is {:.3g} N",
                               logs.size(), std::pow(10.0, typical))},
         .help = "check the units of its modulus (N/mm^2 = MPa; legacy K is in Pa) and "
                 "radius (mm)"});
  }
}

}  // namespace sinew::lint
