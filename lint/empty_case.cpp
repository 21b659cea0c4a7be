// W1015: a load case that sets no muscle force, length or activation and puts no non-zero
// point load on a node that can move loads nothing: it solves the model as written.
#include <cmath>

#include "lint/rules.hpp"

namespace sinew::lint {
namespace {

bool drives(const ir::MuscleSetting& s) {
  return (s.force && *s.force != 0) || s.rest_length || (s.activation && *s.activation > 0);
}

}  // namespace

void check_empty_cases(Context& cx) {
  const ir::Model& m = cx.model();
  for (size_t i = 0; i < m.cases.size(); ++i) {
    const ir::LoadCase& c = m.cases[i];
    bool any = false, on_ground = false;
    for (const auto& s : c.muscles) any = any || drives(s);
    for (const auto& l : c.loads) {
      bool nonzero = l.force[0] != 0 || l.force[1] != 0 || l.force[2] != 0;
      bool fixed = l.node.index() < m.nodes.size() && cx.held(l.node);
      any = any || (nonzero && !fixed);
      on_ground = on_ground || (nonzero && fixed);
    }
    if (any) continue;
    Finding f{.code = support::Code::lint_empty_case,
              .where = c.prov,
              .message = "load case " + quoted(c.name, i) + " loads nothing",
              .label = "no muscle force, length, activation or point load",
              .help = "set a muscle force or a point load in the case, or remove it"};
    if (on_ground)
      f.notes.push_back("its point loads are all on grounded nodes, which take them directly");
    cx.report(f);
  }
}

}  // namespace sinew::lint
