// W1010-W1012: a `param`, submodel or variant that the frontend saw defined but never used
// (it records `used = false`; IR built elsewhere defaults to used). Dead definitions mislead a
// reader and, for params and variants, make batch runs vary something that changes nothing.
#include "lint/rules.hpp"

namespace sinew::lint {

void check_unused_definitions(Context& cx) {
  const ir::Model& m = cx.model();
  for (const auto& p : m.params) {
    if (p.used) continue;
    cx.report({.code = support::Code::lint_unused_param,
               .where = p.prov,
               .message = "parameter `" + p.name + "` is never used",
               .label = "defined here",
               .notes = {"setting it with --set or varying it in a batch changes nothing"},
               .help = "use it or remove it"});
  }
  for (const auto& s : m.submodels) {
    if (s.used) continue;
    cx.report({.code = support::Code::lint_unused_submodel,
               .where = s.prov,
               .message = "submodel `" + s.name + "` is never instantiated",
               .label = "defined here",
               .help = "instantiate it or remove it"});
  }
  for (const auto& v : m.variants) {
    if (v.used) continue;
    cx.report({.code = support::Code::lint_unused_variant,
               .where = v.prov,
               .message = "variant `" + v.name + "` is never used",
               .label = "no statement depends on its choice",
               .notes = {"every choice gives the same model"},
               .help = "use it in a statement or remove it"});
  }
}

}  // namespace sinew::lint
