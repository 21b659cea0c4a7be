// The project lint config, `.sinew-lint.json`, found from a model's folder upward:
//   {"sinew_lint_version": 1,
//    "rules": {"W1003": "off", "stiffness-outlier": "error", "first-order-mechanism": "warning"},
//    "warnings_as_errors": false}
// It sets per-rule severities below the command line's -W flags, which always win.
// Owned by the lint engineer (see docs/lint.md); check.cpp calls it once per model file.
#pragma once
#include <map>
#include <optional>
#include <string>

#include "support/diagnostics.hpp"

namespace sinew::engine {

inline constexpr const char* kLintConfigName = ".sinew-lint.json";

/// The nearest `.sinew-lint.json` in the folder of `model_path` or any folder above it.
std::optional<std::string> find_lint_config(const std::string& model_path);

/// Reads a config through `sm` (so that its problems have carets) into a policy. Invalid JSON
/// (W1018) gives an empty policy; a bad entry is reported (W1017 unknown code with a
/// did-you-mean, W1018 bad level or key) and skipped.
support::SeverityPolicy load_lint_config(const std::string& path, support::SourceManager& sm,
                                         support::DiagnosticEngine& diags);

/// The config's policy under the command line's: entries for a code the command line names are
/// dropped (so `-Wfirst-order-mechanism` re-enables a rule the config turned off); -Werror from
/// either.
support::SeverityPolicy merge_policies(const support::SeverityPolicy& config,
                                       const support::SeverityPolicy& command_line);

/// find + load + merge, the policy for one model file; each config is read (and its problems
/// reported) once however many models share it.
class LintConfigs {
 public:
  support::SeverityPolicy policy_for(const std::string& model_path,
                                     const support::SeverityPolicy& command_line,
                                     support::SourceManager& sm, support::DiagnosticEngine& diags);

 private:
  std::map<std::string, support::SeverityPolicy> loaded_;
};

}  // namespace sinew::engine
