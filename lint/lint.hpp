// Lint passes over a verified IR: user-facing warnings with stable W-codes
// (support/codes/lint.def). Per-rule severity is applied by the DiagnosticEngine's SeverityPolicy
// (-W, -Wno-, -Werror=).
#pragma once
#include <string>
#include <vector>

#include "ir/model.hpp"
#include "support/diagnostics.hpp"

namespace sinew::lint {

struct Options {
  /// Folders of library files (the stdlib). Lints report on the user's files only: a finding
  /// inside a library file moves to the user's instantiation that led there, or is dropped
  /// (the stdlib's own unused `Junction` is not the user's concern).
  std::vector<std::string> library_dirs{};
};

/// Runs every lint rule over `model` (which passed ir::verify), reporting through provenance.
void run(const ir::Model& model, support::DiagnosticEngine& diags, const Options& options = {});

}  // namespace sinew::lint
