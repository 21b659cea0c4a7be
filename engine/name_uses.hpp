// Where each name of a document is used, resolved by the language's scope rules
// (docs/language.md 3 and 6) on the syntax trees: a loop body, an `if` branch, a case and a
// submodel body each open a scope for lets, params and loop variables; nodes, links, surfaces
// and instances belong to the file (or to the submodel they are written in) wherever the loop
// or branch that makes them is; a submodel body also sees the file's top-level names;
// `radial.M` is the `M` of the submodel that `radial` instantiates (or mirrors). Keyword
// arguments (`normal=`, `wrap=`) are not names, except an instance's `L=` (its submodel's
// parameter). Resolution is by scope, not by type: where one scope defines a node and a let
// of the same spelling, an operand of arithmetic is taken as the let, anything else as the
// node.
#pragma once
#include <vector>

#include "engine/document_index.hpp"
#include "grammar/syntax.hpp"

namespace sinew::engine {

struct IndexedTree {
  const syntax::File* tree = nullptr;
  const std::vector<NameDef>* defs = nullptr;  ///< the tree's definitions (DocumentIndex)
};

/// Every use in `trees` of a name that `trees` define; a name defined nowhere (a variant's
/// choice, a misspelling) has none. trees[0] is the document, the rest its imports, whose
/// top-level names the document sees.
std::vector<NameUse> resolve_uses(const std::vector<IndexedTree>& trees);

}  // namespace sinew::engine
