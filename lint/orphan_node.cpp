// W1001: a node that no element touches takes no part in equilibrium; usually a typo in an
// element's path or a leftover. Insertions count as touched (they sit on their bone), and a
// node anchoring a surface is in use.
#include "lint/rules.hpp"

namespace sinew::lint {

void check_orphan_nodes(Context& cx) {
  const ir::Model& m = cx.model();
  std::vector<bool> anchors(m.nodes.size(), false);
  for (const auto& s : m.surfaces)
    for (const auto& a : {s.anchor_a, s.anchor_b})
      if (a && a->index() < anchors.size()) anchors[a->index()] = true;
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const ir::Node& n = m.nodes[i];
    if (!cx.elements_at(ir::NodeId(static_cast<int32_t>(i))).empty()) continue;
    if (n.kind == ir::NodeKind::insertion || anchors[i]) continue;
    cx.report({.code = support::Code::lint_orphan_node,
               .where = n.prov,
               .message = "node " + quoted(n.name, i) + " is not part of any element",
               .label = "no element touches this node",
               .help = "connect it to an element or remove it"});
  }
}

}  // namespace sinew::lint
