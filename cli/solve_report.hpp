// Turns a case that the runtime did not solve into a diagnostic that points at the source:
// S7001 (not converged), S7002 (mechanism) or S7003 (non-finite), through the worst node's
// provenance, with the solver's numbers as notes.
#pragma once
#include "ir/model.hpp"
#include "runtime/solve.hpp"
#include "support/diagnostics.hpp"

namespace sinew::cli {

/// Reports `result` if it did not converge; does nothing for a converged case.
void report_unsolved(const ir::Model& model, const runtime::CaseResult& result,
                     const runtime::SolverOptions& options, support::DiagnosticEngine& diags);

}  // namespace sinew::cli
