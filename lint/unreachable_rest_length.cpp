// W1005: a strand whose rest length exceeds the longest its path can ever be is slack in every
// case: it carries nothing. The bound comes from grounded nodes and bones (see reach.hpp), so
// strands whose ends may wander freely are never reported.
#include <fmt/format.h>

#include "lint/reach.hpp"
#include "lint/rules.hpp"

namespace sinew::lint {

void check_unreachable_rest_length(Context& cx) {
  const ir::Model& m = cx.model();
  Reach reach(cx);
  for (size_t i = 0; i < m.elements.size(); ++i) {
    const ir::Element& e = m.elements[i];
    if (!ir::pulls_only(e.kind) || !uses_rest_length(e.law.kind) || !e.wraps.empty()) continue;
    auto longest = reach.max_length(e);
    if (!longest || e.rest_length <= *longest * (1 + 1e-3) + 1e-6) continue;
    bool all_held = true;
    for (ir::NodeId n : e.path) all_held = all_held && cx.held(n);
    cx.report(
        {.code = support::Code::lint_unreachable_rest_length,
         .where = e.prov,
         .message = fmt::format("{} {} is always slack: its rest length {:g} mm is longer "
                                "than its path can ever be ({:.4g} mm)",
                                ir::to_string(e.kind), quoted(e.name, i), e.rest_length, *longest),
         .label = "never taut",
         .notes = {all_held ? "every node of its path is grounded, so its length is fixed"
                            : "its nodes are tied to grounded nodes by bones, which bounds "
                              "how far apart they can be"},
         .help = fmt::format("shorten the rest length below {:.4g} mm, or check the "
                             "element's nodes",
                             *longest)});
  }
}

}  // namespace sinew::lint
