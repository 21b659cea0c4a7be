// Warnings from the solved geometry (runtime::CaseResult::surface_findings), at the strand's
// statement: S7010 (an end inside the surface it wraps: the wrap is ignored) and S7011 (a
// strand running inside a surface it does not wrap, with the depth).
#pragma once
#include "ir/model.hpp"
#include "runtime/solve.hpp"
#include "support/diagnostics.hpp"

namespace sinew::engine {

/// One diagnostic per finding of `result` (S7011 only for a converged case: an unsolved one
/// has no geometry to judge).
void report_surfaces(const ir::Model& model, const runtime::CaseResult& result,
                     support::DiagnosticEngine& diags);

}  // namespace sinew::engine
