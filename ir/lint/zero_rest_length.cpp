// W1004: an element of zero rest length has an undefined strain (l - L0) / L0: its tension is
// infinite as soon as it has any length. Force-source muscles ignore their rest length.
#include "ir/lint/rules.hpp"

namespace sinew::lint {

void check_zero_rest_length(Context& cx) {
  const ir::Model& m = cx.model();
  for (size_t i = 0; i < m.elements.size(); ++i) {
    const ir::Element& e = m.elements[i];
    if (e.law.kind == ir::LawKind::force_source || e.rest_length > 1e-12) continue;
    cx.report({.code = support::Code::lint_zero_rest_length,
               .where = e.prov,
               .message = std::string(ir::to_string(e.kind)) + " " + quoted(e.name, i) +
                          " has a rest length of zero",
               .label = "rest length 0 mm",
               .notes = {"strain is (l - L0) / L0, so its tension is undefined"},
               .help = "give the rest length in mm (the distance between its nodes is a "
                       "common choice)"});
  }
}

}  // namespace sinew::lint
