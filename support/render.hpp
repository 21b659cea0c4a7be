// The three renderings of diagnostics: human text (rustc style), JSON (CLI.md schema) and
// SARIF 2.1.0. All read carets from the SourceManager's buffers.
#pragma once
#include <string>
#include <vector>

#include "support/diagnostics.hpp"
#include "support/utf8.hpp"

namespace sinew::support {

struct TextOptions {
  bool color = false;
  /// Longest stretch of a source line shown; longer lines are windowed around the span.
  size_t max_line_width = 120;
  /// Errors shown per file (0: all); the rest are counted in a closing note. JSON and SARIF
  /// always hold every diagnostic.
  size_t error_limit = 0;
};

std::string render_text(const Diagnostic& d, const SourceManager& sm, const TextOptions& opt = {});
/// Every diagnostic (suppressed ones skipped) followed by an "N errors, M warnings" summary.
std::string render_text_all(const std::vector<Diagnostic>& ds, const SourceManager& sm,
                            const TextOptions& opt = {});
std::string render_json(const std::vector<Diagnostic>& ds, const SourceManager& sm);
std::string render_sarif(const std::vector<Diagnostic>& ds, const SourceManager& sm,
                         std::string_view tool_version);

}  // namespace sinew::support
