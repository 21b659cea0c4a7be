#include "lint/graph.hpp"

#include <numeric>

namespace sinew::lint {
namespace {

struct UnionFind {
  std::vector<size_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  size_t find(size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(size_t a, size_t b) {
    if (a < parent.size() && b < parent.size()) parent[find(a)] = find(b);
  }
};

}  // namespace

Parts connected_parts(const ir::Model& m) {
  UnionFind uf(m.nodes.size());
  for (const auto& e : m.elements)
    for (size_t i = 1; i < e.path.size(); ++i) uf.join(e.path[0].index(), e.path[i].index());
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const ir::Node& n = m.nodes[i];
    if (n.kind != ir::NodeKind::insertion || !n.bone || n.bone->index() >= m.elements.size())
      continue;
    for (ir::NodeId end : m.element(*n.bone).path) uf.join(i, end.index());
  }
  for (const auto& s : m.surfaces)
    if (s.anchor_a && s.anchor_b) uf.join(s.anchor_a->index(), s.anchor_b->index());
  Parts parts;
  parts.part_of.assign(m.nodes.size(), -1);
  std::vector<int32_t> id_of_root(m.nodes.size(), -1);
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    size_t root = uf.find(i);
    if (id_of_root[root] < 0) id_of_root[root] = parts.count++;
    parts.part_of[i] = id_of_root[root];
  }
  return parts;
}

}  // namespace sinew::lint
