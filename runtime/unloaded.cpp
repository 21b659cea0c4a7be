#include "runtime/unloaded.hpp"

#include <algorithm>
#include <cmath>

namespace sinew::runtime {
namespace {

/// CSR from (key, value) pairs with keys in [0, n).
void to_csr(size_t n, const std::vector<std::pair<int32_t, int32_t>>& pairs,
            std::vector<uint32_t>& begin, std::vector<int32_t>& values) {
  begin.assign(n + 1, 0);
  for (const auto& [k, v] : pairs) ++begin[static_cast<size_t>(k) + 1];
  for (size_t i = 0; i < n; ++i) begin[i + 1] += begin[i];
  values.assign(pairs.size(), 0);
  std::vector<uint32_t> fill(begin.begin(), begin.end() - 1);
  for (const auto& [k, v] : pairs) values[fill[static_cast<size_t>(k)]++] = v;
}

}  // namespace

void mark_loaded(const Model& model, Incidence& inc) {
  std::fill(inc.loaded.begin(), inc.loaded.end(), 0);
  for (size_t i = 0; i < model.nodes(); ++i)
    if (model.load.col(static_cast<Eigen::Index>(i)).squaredNorm() > 0)
      for (size_t k = 0; k < 2; ++k)
        if (model.weight[i][k] != 0) inc.loaded[static_cast<size_t>(model.source[i][k])] = 1;
}

Incidence node_incidence(const Model& model) {
  Incidence inc;
  const size_t n = model.nodes();
  std::vector<std::pair<int32_t, int32_t>> pairs;
  for (size_t e = 0; e < model.elements(); ++e)
    for (uint32_t p = model.path_begin[e]; p < model.path_begin[e + 1]; ++p) {
      const size_t node = static_cast<size_t>(model.path_nodes[p]);
      for (size_t k = 0; k < 2; ++k)
        if (model.weight[node][k] != 0)
          pairs.emplace_back(model.source[node][k], static_cast<int32_t>(e));
    }
  to_csr(n, pairs, inc.element_begin, inc.elements);
  pairs.clear();
  for (size_t s = 0; s < model.surfaces.size(); ++s)
    for (int32_t a : {model.surfaces[s].anchor_a, model.surfaces[s].anchor_b})
      if (a >= 0)
        for (size_t k = 0; k < 2; ++k)
          if (model.weight[static_cast<size_t>(a)][k] != 0)
            pairs.emplace_back(model.source[static_cast<size_t>(a)][k], static_cast<int32_t>(s));
  to_csr(n, pairs, inc.surface_begin, inc.surfaces);
  inc.loaded.assign(n, 0);
  mark_loaded(model, inc);
  return inc;
}

int find_unloaded(const Model& model, const Incidence& inc, const Workspace& ws,
                  double zero_tension, std::vector<uint8_t>& out) {
  const size_t n = model.nodes();
  for (size_t i = 0; i < n; ++i) out[i] = model.dof_count[i] > 0 && !inc.loaded[i] ? 1 : 0;
  // A node on its surface pressed by no more than zero_tension is as unloaded as a free one
  // (a touching contact with no force holds nothing along the surface).
  for (size_t c = 0; c < model.contacts.size(); ++c)
    if (ws.contact_active[c] && std::abs(ws.contact_force[c]) > zero_tension) {
      const size_t node = static_cast<size_t>(model.contacts[c].node);
      for (size_t k = 0; k < 2; ++k)
        if (model.weight[node][k] != 0) out[static_cast<size_t>(model.source[node][k])] = 0;
    }
  int count = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!out[i]) continue;
    for (uint32_t k = inc.element_begin[i]; k < inc.element_begin[i + 1] && out[i]; ++k)
      if (std::abs(ws.tension[static_cast<size_t>(inc.elements[k])]) > zero_tension) out[i] = 0;
    for (uint32_t k = inc.surface_begin[i]; k < inc.surface_begin[i + 1] && out[i]; ++k)
      if (ws.surface_force.col(inc.surfaces[k]).norm() > zero_tension) out[i] = 0;
    count += out[i];
  }
  return count;
}

}  // namespace sinew::runtime
