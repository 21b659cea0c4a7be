// Dragging a node in the studio's view: where in the text its start position is written, and
// the edit that writes a new one. The text stays the one source of truth, so a position is
// only rewritten where the text holds it as a literal: the numbers of the JOINT statement that
// made the node (found through its provenance span), or the default of a top-level `param`
// that a coordinate names. A coordinate that is computed (an expression, a `let`, a loop, an
// instance, a mirror, an insertion on a bone) is refused with the reason, never guessed at.
#pragma once
#include <string>
#include <vector>

#include "grammar/syntax.hpp"
#include "ir/model.hpp"

namespace sinew::studio {

struct TextEdit {
  support::Span span;       ///< the bytes replaced (in the model's file)
  std::string replacement;  ///< the new literal, in the unit written there
  std::string param;        ///< the param whose default this is; empty for the statement's own
};

struct MovePlan {
  std::vector<TextEdit> edits;  ///< disjoint; empty when refused or nothing changes
  std::string refusal;          ///< why the position cannot be rewritten; empty when it can
};

/// The edits that give node `node` of `model` (compiled from `file`) the start position `to`
/// (mm). Only the coordinates that change (by more than 1e-6 mm) are rewritten, so a drag in
/// a view plane may leave a computed third coordinate alone.
MovePlan plan_move(const syntax::File& file, const ir::Model& model, const std::string& node,
                   const ir::Vec3& to);

/// `value` in a literal's text: rounded to `decimals` places, trailing zeros dropped.
std::string format_literal(double value, int decimals);

}  // namespace sinew::studio
