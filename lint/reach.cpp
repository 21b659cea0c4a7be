#include "lint/reach.hpp"

#include <functional>
#include <limits>
#include <queue>

namespace sinew::lint {

bool uses_rest_length(ir::LawKind k) {
  return k != ir::LawKind::force_source && k != ir::LawKind::length_actuator &&
         k != ir::LawKind::hill;
}

Reach::Reach(const Context& cx) : m_(cx.model()) {
  size_t n = m_.nodes.size();
  std::vector<std::vector<std::pair<size_t, double>>> adj(n);
  auto link = [&](size_t a, size_t b, double len) {
    if (a >= n || b >= n || !(len >= 0)) return;
    adj[a].push_back({b, len});
    adj[b].push_back({a, len});
  };
  for (const auto& e : m_.elements)
    if (e.kind == ir::ElementKind::bone && e.path.size() == 2)
      link(e.path[0].index(), e.path[1].index(), e.rest_length);
  for (size_t i = 0; i < n; ++i) {
    const ir::Node& node = m_.nodes[i];
    if (node.kind != ir::NodeKind::insertion || !node.bone) continue;
    if (node.bone->index() >= m_.elements.size()) continue;
    const ir::Element& bone = m_.element(*node.bone);
    if (bone.path.size() != 2) continue;
    link(i, bone.path[0].index(), node.t * bone.rest_length);
    link(i, bone.path[1].index(), (1 - node.t) * bone.rest_length);
  }
  source_.assign(n, -1);
  radius_.assign(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (size_t i = 0; i < n; ++i) {
    if (!cx.held(ir::NodeId(static_cast<int32_t>(i)))) continue;
    source_[i] = static_cast<int32_t>(i);
    radius_[i] = 0;
    queue.push({0.0, i});
  }
  while (!queue.empty()) {
    auto [d, u] = queue.top();
    queue.pop();
    if (d > radius_[u]) continue;
    for (auto [v, len] : adj[u]) {
      if (d + len >= radius_[v]) continue;
      radius_[v] = d + len;
      source_[v] = source_[u];
      queue.push({radius_[v], v});
    }
  }
}

std::optional<double> Reach::max_distance(ir::NodeId a, ir::NodeId b) const {
  if (a.index() >= source_.size() || b.index() >= source_.size()) return std::nullopt;
  int32_t ga = source_[a.index()], gb = source_[b.index()];
  if (ga < 0 || gb < 0) return std::nullopt;
  double between = distance(m_.nodes[static_cast<size_t>(ga)].position,
                            m_.nodes[static_cast<size_t>(gb)].position);
  return between + radius_[a.index()] + radius_[b.index()];
}

std::optional<double> Reach::max_length(const ir::Element& e) const {
  double total = 0;
  for (size_t i = 1; i < e.path.size(); ++i) {
    auto d = max_distance(e.path[i - 1], e.path[i]);
    if (!d) return std::nullopt;
    total += *d;
  }
  return total;
}

}  // namespace sinew::lint
