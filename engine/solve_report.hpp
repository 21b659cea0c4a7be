// Turns a case that the runtime did not solve into a diagnostic that points at the source:
// S7001 (not converged), S7002 (mechanism) or S7003 (non-finite), through the worst node's
// provenance, with the solver's numbers as notes. A solved case whose report lists nodes that
// carry no force gets the warning S7004 (unloaded-node) at the first of them.
#pragma once
#include "ir/model.hpp"
#include "runtime/solve.hpp"
#include "support/diagnostics.hpp"

namespace sinew::engine {

/// Reports `result` if it did not converge; for a converged case, only its unloaded nodes.
void report_unsolved(const ir::Model& model, const runtime::CaseResult& result,
                     const runtime::SolverOptions& options, support::DiagnosticEngine& diags);

}  // namespace sinew::engine
