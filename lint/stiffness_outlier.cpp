// W1014: an element whose axial stiffness EA (N) is 100 times or more away from the median of
// its neighbours' (elements sharing a node, of the same class: bones with bones, strands with
// strands) is most likely a unit slip: a modulus in Pa for MPa, a radius in m for mm.
// Force-source muscles have no stiffness and are skipped.
//
// Cost: O(n log^2 n). Each node keeps the sorted log10 EA of its elements per class, and each
// node pair shared by elements keeps those elements' values too. A two-node element's
// neighbours are A u B minus itself (A, B: its ends' lists; A n B: the pair's list), so the
// number of neighbours at or below x is |A<=x| + |B<=x| - |AnB<=x| - [self <= x], and the
// median is found by bisection on the sorted values. Longer paths (via points, few) visit
// their nodes' elements once each, marked by a stamp. A star of 1e5 strands on one node used
// to take hours (cubic); it now takes well under a second.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "lint/rules.hpp"

namespace sinew::lint {
namespace {

constexpr double kOrders = 2.0;  // log10 of the factor that counts as an outlier

bool has_stiffness(const ir::Element& e) {
  return e.law.kind != ir::LawKind::force_source && axial_stiffness(e) > 0;
}

using Sorted = std::vector<double>;

size_t at_most(const Sorted& v, double x) {
  return static_cast<size_t>(std::upper_bound(v.begin(), v.end(), x) - v.begin());
}

uint64_t pair_key(ir::NodeId a, ir::NodeId b, bool bone) {
  const auto lo = static_cast<uint64_t>(std::min(a.index(), b.index()));
  const auto hi = static_cast<uint64_t>(std::max(a.index(), b.index()));
  return (lo << 33) | (hi << 1) | (bone ? 1 : 0);
}

/// Per class (0 strands, 1 bones): every node's sorted values, and every node pair's.
struct Index {
  std::vector<Sorted> node[2];
  std::unordered_map<uint64_t, Sorted> pairs;
  std::vector<double> value;  ///< per element: log10 EA, NaN when it has no stiffness
};

Index build_index(const ir::Model& m) {
  Index ix;
  for (auto& v : ix.node) v.assign(m.nodes.size(), {});
  ix.value.assign(m.elements.size(), NAN);
  for (size_t i = 0; i < m.elements.size(); ++i) {
    const ir::Element& e = m.elements[i];
    if (!has_stiffness(e)) continue;
    const double v = ix.value[i] = std::log10(axial_stiffness(e));
    const bool bone = e.kind == ir::ElementKind::bone;
    std::vector<ir::NodeId> nodes(e.path.begin(), e.path.end());
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    for (size_t a = 0; a < nodes.size(); ++a) {
      ix.node[bone][nodes[a].index()].push_back(v);
      for (size_t b = a + 1; b < nodes.size(); ++b)
        ix.pairs[pair_key(nodes[a], nodes[b], bone)].push_back(v);
    }
  }
  for (auto& per_class : ix.node)
    for (Sorted& s : per_class) std::sort(s.begin(), s.end());
  for (auto& [key, s] : ix.pairs) std::sort(s.begin(), s.end());
  return ix;
}

/// The k-th smallest (0-based) neighbour value of two-node element with ends a, b.
double kth_of_pair(const Sorted& a, const Sorted& b, const Sorted& both, double self, size_t k) {
  const auto count = [&](double x) {
    return at_most(a, x) + at_most(b, x) - at_most(both, x) - (self <= x ? 1 : 0);
  };
  double best = INFINITY;
  for (const Sorted* side : {&a, &b}) {  // the smallest value in either list with count > k
    size_t lo = 0, hi = side->size();
    while (lo < hi) {
      const size_t mid = (lo + hi) / 2;
      if (count((*side)[mid]) > k)
        hi = mid;
      else
        lo = mid + 1;
    }
    if (lo < side->size()) best = std::min(best, (*side)[lo]);
  }
  return best;
}

double median_sorted(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

/// Neighbour count and median of element i (same class, each neighbour once).
std::pair<size_t, double> neighbour_median(const Context& cx, const Index& ix, size_t i,
                                           std::vector<size_t>& stamp) {
  const ir::Model& m = cx.model();
  const ir::Element& e = m.elements[i];
  const bool bone = e.kind == ir::ElementKind::bone;
  if (e.path.size() == 2 && e.path[0] != e.path[1]) {
    static const Sorted kNone;
    const Sorted& a = ix.node[bone][e.path[0].index()];
    const Sorted& b = ix.node[bone][e.path[1].index()];
    const auto it = ix.pairs.find(pair_key(e.path[0], e.path[1], bone));
    const Sorted& both = it == ix.pairs.end() ? kNone : it->second;
    const size_t n = a.size() + b.size() - both.size() - 1;
    if (n < 2) return {n, 0};
    const double self = ix.value[i];
    const double upper = kth_of_pair(a, b, both, self, n / 2);
    if (n % 2) return {n, upper};
    return {n, 0.5 * (kth_of_pair(a, b, both, self, n / 2 - 1) + upper)};
  }
  std::vector<double> logs;
  stamp[i] = i + 1;
  for (ir::NodeId node : e.path)
    for (ir::ElementId o : cx.elements_at(node)) {
      if (stamp[o.index()] == i + 1) continue;
      stamp[o.index()] = i + 1;
      const ir::Element& other = m.element(o);
      if (std::isnan(ix.value[o.index()]) || (other.kind == ir::ElementKind::bone) != bone)
        continue;
      logs.push_back(ix.value[o.index()]);
    }
  if (logs.size() < 2) return {logs.size(), 0};
  return {logs.size(), median_sorted(std::move(logs))};
}

}  // namespace

void check_stiffness_outliers(Context& cx) {
  const ir::Model& m = cx.model();
  const Index ix = build_index(m);
  std::vector<size_t> stamp(m.elements.size(), 0);
  for (size_t i = 0; i < m.elements.size(); ++i) {
    const ir::Element& e = m.elements[i];
    if (std::isnan(ix.value[i])) continue;
    const auto [count, typical] = neighbour_median(cx, ix, i, stamp);
    if (count < 2) continue;  // one neighbour cannot say which of the two is off
    const double mine = ix.value[i];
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
                               count, std::pow(10.0, typical))},
         .help = "check the units of its modulus (N/mm^2 = MPa; legacy K is in Pa) and "
                 "radius (mm)"});
  }
}

}  // namespace sinew::lint
