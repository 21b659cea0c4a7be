// W1006: a strand whose every path node is grounded keeps one length whatever the case does,
// so no case can load it: it only passes a constant force (or none) between grounded nodes.
// Strands that are also always slack are W1005's.
#include <fmt/format.h>

#include "lint/reach.hpp"
#include "lint/rules.hpp"

namespace sinew::lint {
namespace {

double path_length(const ir::Model& m, const ir::Element& e) {
  double total = 0;
  for (size_t i = 1; i < e.path.size(); ++i)
    total += distance(m.node(e.path[i - 1]).position, m.node(e.path[i]).position);
  return total;
}

bool surface_moves(const ir::Model& m, const ir::Element& e) {
  for (const auto& w : e.wraps)
    if (w.surface.index() < m.surfaces.size() && m.surface(w.surface).anchor_a) return true;
  return false;
}

// A muscle's tension is the case's (a force, an activation): only its length is fixed. The
// length of a wrapped path is not printed (the lint has the tangent points, not the arcs).
bool driven(const ir::Element& e) {
  return e.law.kind == ir::LawKind::force_source || e.law.kind == ir::LawKind::hill ||
         e.law.kind == ir::LawKind::length_actuator;
}

std::string fixed_length_note(const ir::Element& e, double straight_length) {
  const std::string length = e.wraps.empty()
                                 ? fmt::format("its path stays {:.4g} mm long", straight_length)
                                 : std::string("its path over its surfaces keeps one length");
  return driven(e) ? length + ", so whatever tension a case gives it goes straight to ground"
                   : length + ", so its tension never changes";
}

}  // namespace

void check_grounded_strands(Context& cx) {
  const ir::Model& m = cx.model();
  for (size_t i = 0; i < m.elements.size(); ++i) {
    const ir::Element& e = m.elements[i];
    if (!ir::pulls_only(e.kind) || e.path.size() < 2 || surface_moves(m, e)) continue;
    bool all_held = true;
    for (ir::NodeId n : e.path) all_held = all_held && cx.held(n);
    if (!all_held) continue;
    double len = path_length(m, e);
    if (e.wraps.empty() && uses_rest_length(e.law.kind) && e.rest_length > len * (1 + 1e-3) + 1e-6)
      continue;  // W1005 reports it
    cx.report({.code = support::Code::lint_grounded_strand,
               .where = e.prov,
               .message = fmt::format(
                   "{} {} has both ends grounded: {}", ir::to_string(e.kind), quoted(e.name, i),
                   driven(e) ? "its pull reaches no free node" : "no case can load it"),
               .label = "its length is fixed",
               .notes = {fixed_length_note(e, len)},
               .help = "free one of its nodes, or remove the element"});
  }
}

}  // namespace sinew::lint
