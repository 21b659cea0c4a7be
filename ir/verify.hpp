// The IR verifier: every structural invariant that the runtime relies on, checked once after
// lowering so that the runtime never re-validates. A failure is a compiler bug, not a user
// mistake: it is reported as an internal error (E0009) pointing at the entity's statement.
#pragma once
#include "ir/model.hpp"
#include "support/diagnostics.hpp"

namespace sinew::ir {

/// Checks `model` and reports each broken invariant as E0009 through `diags` (with the
/// entity's provenance span when it has one). Returns true when the model is well formed.
///
/// Invariants: ids in range; element paths of >= 2 nodes with no segment joining a node to
/// itself; finite positions, lengths, moduli, radii, law parameters and loads; rest length > 0
/// (mm); EA > 0 (N) for stiffness laws; insertion nodes on a bone element with t in [0, 1];
/// hinge and slider axes zero or unit; wraps on an existing segment and surface; surfaces with
/// radius > 0 (mm); cases, reports, mirrors referring to existing entities; unique node,
/// element and case names; every provenance id in range with spans inside their files.
bool verify(const Model& model, support::DiagnosticEngine& diags);

}  // namespace sinew::ir
