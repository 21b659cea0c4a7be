// W1009: two elements of the same kind along the same path (either direction) double the
// stiffness there, which is rarely meant: usually a line pasted twice.
#include <map>

#include "lint/rules.hpp"

namespace sinew::lint {
namespace {

bool same_properties(const ir::Element& a, const ir::Element& b) {
  return a.rest_length == b.rest_length && a.modulus == b.modulus && a.radius == b.radius &&
         a.law.kind == b.law.kind && a.law.ea == b.law.ea && a.law.params == b.law.params;
}

}  // namespace

void check_duplicate_elements(Context& cx) {
  const ir::Model& m = cx.model();
  // (kind, path in its canonical direction, wrapped surfaces) -> first element with it.
  std::map<std::pair<int, std::vector<int32_t>>, size_t> first;
  for (size_t i = 0; i < m.elements.size(); ++i) {
    const ir::Element& e = m.elements[i];
    std::vector<int32_t> fwd, rev;
    for (ir::NodeId n : e.path) fwd.push_back(n.value);
    rev.assign(fwd.rbegin(), fwd.rend());
    std::vector<int32_t> key = std::min(fwd, rev);
    key.push_back(-1);  // separator: the surfaces wrapped, in order
    for (const auto& w : e.wraps) key.push_back(w.surface.value);
    auto [it, fresh] = first.try_emplace({static_cast<int>(e.kind), key}, i);
    if (fresh) continue;
    const ir::Element& orig = m.elements[it->second];
    bool same = same_properties(e, orig);
    cx.report({.code = support::Code::lint_duplicate_element,
               .where = e.prov,
               .message = std::string(ir::to_string(e.kind)) + " " + quoted(e.name, i) +
                          (same ? " duplicates " : " runs along the same path as ") +
                          quoted(orig.name, it->second),
               .label = same ? "identical element" : "same kind and path",
               .related = {{orig.prov, "first defined here"}},
               .notes = {same ? "the two act as one element of twice the stiffness"
                              : "their properties differ; if both are meant, give one its own "
                                "via node"},
               .help = "remove one of them"});
  }
}

}  // namespace sinew::lint
