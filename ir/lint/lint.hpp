// Lint passes over a verified IR: user-facing warnings with stable W-codes
// (support/codes/lint.def). Per-rule severity is applied by the DiagnosticEngine's SeverityPolicy
// (-W, -Wno-, -Werror=).
#pragma once
#include "ir/model.hpp"
#include "support/diagnostics.hpp"

namespace sinew::lint {

/// Runs every lint rule over `model` (which passed ir::verify), reporting through provenance.
void run(const ir::Model& model, support::DiagnosticEngine& diags);

}  // namespace sinew::lint
