// PRIVATE to grammar/: the per-line pre-check run before the grammar sees a line. It rejects
// bytes that are not text (invalid UTF-8, control characters) and nesting deep enough to
// exhaust the parser's stack, in one linear pass over each line.
#pragma once
#include <cstddef>
#include <string_view>

#include "support/diagnostics.hpp"

namespace sinew::grammar {

struct LineProblem {
  enum Kind { none, invalid_utf8, control_byte, too_deep } kind = none;
  size_t offset = 0;  ///< the offending byte
  size_t length = 1;
};

class LineChecker {
 public:
  explicit LineChecker(std::string_view text) : text_(text) {}
  /// Checks [from, end of that line); sets *line_end to the offset after its newline.
  LineProblem check(size_t from, size_t* line_end) const;

 private:
  std::string_view text_;
};

/// Reports `p` (E0101 for bytes, E0100 for nesting).
void report_line_problem(support::DiagnosticEngine& diags, support::FileId file,
                         const LineProblem& p);

/// Length of the valid UTF-8 sequence at s[i], or 0 when it is not valid.
size_t utf8_sequence_length(std::string_view s, size_t i);

}  // namespace sinew::grammar
