// W1003: a free node held by a single strand and not loaded by any case has nothing to
// balance the strand's pull: at equilibrium the strand is slack or the node sits on the line
// of its neighbours. Usually a path that forgot a node.
#include "lint/rules.hpp"

namespace sinew::lint {

void check_single_strand_nodes(Context& cx) {
  const ir::Model& m = cx.model();
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const ir::Node& n = m.nodes[i];
    ir::NodeId id(static_cast<int32_t>(i));
    const auto& at = cx.elements_at(id);
    if (n.kind != ir::NodeKind::free || at.size() != 1 || cx.point_loaded(id)) continue;
    const ir::Element& e = m.element(at[0]);
    if (!ir::pulls_only(e.kind)) continue;
    // A via node of the strand is pulled by both of its sides: it slides onto the straight
    // line between its neighbours (the strand stays taut), it does not make the strand slack.
    const bool via = e.path.front() != id && e.path.back() != id;
    cx.report(
        {.code = support::Code::lint_single_strand_node,
         .where = n.prov,
         .message = "free node " + quoted(n.name, i) + " is held by one strand only",
         .label = "only " + quoted(e.name, at[0].index()) +
                  (via ? " runs through this node" : " pulls on this node"),
         .related = {{e.prov, "the one strand"}},
         .notes = {via ? "nothing holds this via node off the straight line between its "
                         "neighbours on the path, so it slides onto that line and guides nothing"
                       : "nothing balances the strand's pull, so it ends slack"},
         .help = via ? "ground the via node, give it another element, or drop it from `via=`"
                     : "connect a second element, ground the node or load it in a case"});
  }
}

}  // namespace sinew::lint
