// W1002: a connected part of the network with no grounded node has nothing to react against:
// unloaded it is dead weight, loaded it has no equilibrium at all. Reported once per part, at
// its first node; lone nodes are W1001's.
#include <string>

#include "lint/graph.hpp"
#include "lint/rules.hpp"

namespace sinew::lint {

void check_floating_parts(Context& cx) {
  const ir::Model& m = cx.model();
  Parts parts = connected_parts(m);
  struct Info {
    bool held = false, loaded = false;
    size_t first = 0, size = 0, elements = 0;
  };
  std::vector<Info> info(static_cast<size_t>(parts.count));
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    Info& p = info[static_cast<size_t>(parts.part_of[i])];
    ir::NodeId id(static_cast<int32_t>(i));
    if (p.size++ == 0) p.first = i;
    p.held = p.held || cx.held(id);
    p.loaded = p.loaded || cx.point_loaded(id);
    p.elements += cx.elements_at(id).size();
  }
  for (const auto& c : m.cases)
    for (const auto& ms : c.muscles)
      if (ms.element.index() < m.elements.size() && !m.element(ms.element).path.empty())
        info[static_cast<size_t>(parts.part_of[m.element(ms.element).path[0].index()])].loaded =
            true;
  for (const Info& p : info) {
    if (p.held || p.elements == 0) continue;
    const ir::Node& n = m.nodes[p.first];
    std::string what = p.loaded ? "is loaded but connected to no grounded node"
                                : "is connected to no grounded node and nothing loads it";
    cx.report({.code = support::Code::lint_floating_part,
               .where = n.prov,
               .message = "the part of the network containing node " + quoted(n.name, p.first) +
                          " (" + std::to_string(p.size) + " nodes) " + what,
               .label = "first node of the floating part",
               .notes = {p.loaded ? "a loaded part with nothing to react against has no "
                                    "equilibrium"
                                  : "it takes no part in any equilibrium"},
               .help = "ground one of its nodes, or connect it to the rest of the network"});
  }
}

}  // namespace sinew::lint
