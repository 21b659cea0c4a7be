// W1008: a surface that no element wraps over and no node contacts does nothing.
#include "lint/rules.hpp"

namespace sinew::lint {

void check_unused_surfaces(Context& cx) {
  const ir::Model& m = cx.model();
  std::vector<bool> used(m.surfaces.size(), false);
  for (const auto& e : m.elements)
    for (const auto& w : e.wraps)
      if (w.surface.index() < used.size()) used[w.surface.index()] = true;
  for (const auto& n : m.nodes)
    for (ir::SurfaceId s : n.contacts)
      if (s.index() < used.size()) used[s.index()] = true;
  for (size_t i = 0; i < m.surfaces.size(); ++i) {
    if (used[i]) continue;
    const ir::Surface& s = m.surfaces[i];
    cx.report(
        {.code = support::Code::lint_unused_surface,
         .where = s.prov,
         .message = std::string(ir::to_string(s.kind)) + " " + quoted(s.name, i) + " is never used",
         .label = "no element wraps it and no node contacts it",
         .help = "list it in an element's wraps or a node's contacts, or remove it"});
  }
}

}  // namespace sinew::lint
