// What every sub-command shares: the source manager, the diagnostics engine, the options that
// control rendering and solving, and the rule that turns diagnostics into an exit code.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "support/diagnostics.hpp"
#include "support/source.hpp"

namespace sinew::engine {

/// Exit codes of CLI.md.
enum Exit : int { kOk = 0, kErrors = 1, kUsage = 2, kNotConverged = 3 };

enum class DiagnosticsFormat { text, json, sarif };

/// Options accepted by every command that compiles (CLI.md).
struct CommonOptions {
  std::string color = "auto";               ///< auto | always | never
  std::string diagnostics_format = "text";  ///< text | json | sarif
  double threshold = 0.25;                  ///< N, relax's stopping residual
  double tolerance = 1e-9;                  ///< N, newton's stopping residual
  double under_relaxation = 0.5;            ///< relax: fraction of each displacement applied
  int max_iterations = 0;                   ///< 0: the solver's default cap
  std::vector<std::string> sets;            ///< --set NAME=VALUE
  std::vector<std::string> variants;        ///< --variant NAME=VALUE
  std::vector<std::string> warning_flags;   ///< -W values: error, no-X, error=X, X
  size_t error_limit = 50;                  ///< errors shown per file in text (0: all)
  size_t expansion_limit = 10'000'000;      ///< statements loops and instances may generate
  size_t memory_limit_mib = 512;            ///< MiB of entities they may generate (E0320)
};

/// One run of the driver: every file and command-line buffer, every diagnostic.
class Session {
 public:
  Session() : diags_(sm_) {}
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  support::SourceManager& sources() { return sm_; }
  const support::SourceManager& sources() const { return sm_; }
  support::DiagnosticEngine& diags() { return diags_; }
  const support::DiagnosticEngine& diags() const { return diags_; }

  /// Holds `text` (an option's value) as a buffer so that diagnostics can point into it.
  support::Span add_command_line(std::string text);

  /// Writes every diagnostic to stderr in the chosen format.
  void render(const CommonOptions& options) const;

  /// 2 when a file or option was at fault, 1 for any other error, else 0.
  int exit_code() const;

 private:
  support::SourceManager sm_;
  support::DiagnosticEngine diags_;
};

/// True when diagnostics should be coloured (`auto`: stderr is a terminal, NO_COLOR unset).
bool use_color(const std::string& color);

/// Is `code` one of the driver's usage or I/O codes (exit 2 rather than 1)?
bool is_usage_code(support::Code code);

std::string_view version();

}  // namespace sinew::engine
