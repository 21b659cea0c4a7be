#include "grammar/encoding.hpp"

#include <array>
#include <string>

#include "grammar/syntax.hpp"

namespace sinew::grammar {

size_t utf8_sequence_length(std::string_view s, size_t i) {
  auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  unsigned char c = byte(i);
  if (c < 0x80) return 1;
  size_t n = 0;
  uint32_t cp = 0;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
    cp = c & 0x1Fu;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    cp = c & 0x0Fu;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    cp = c & 0x07u;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0u) != 0x80u) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3Fu);
  }
  // Overlong forms, surrogates and values past U+10FFFF are not valid.
  if ((n == 3 && cp < 0x800) || (n == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
      (cp >= 0xD800 && cp <= 0xDFFF)) {
    return 0;
  }
  return n;
}

namespace {
/// Bytes that need no check beyond "not part of a nesting count": printable ASCII other than
/// `%`, brackets, `^`, `-`, `!` (1), and blanks (2).
constexpr std::array<unsigned char, 256> kQuiet = [] {
  std::array<unsigned char, 256> t{};
  for (int c = 0x21; c < 0x7F; ++c) t[static_cast<size_t>(c)] = 1;
  for (char c : std::string_view("%()[]^-!")) t[static_cast<unsigned char>(c)] = 0;
  t[' '] = 2;
  t['\t'] = 2;
  return t;
}();
}  // namespace

LineProblem LineChecker::check(size_t from, size_t* line_end) const {
  LineProblem problem;
  int depth = 0;
  int unary_run = 0;
  int powers = 0;
  size_t i = from;
  while (i < text_.size() && text_[i] != '\n') {
    unsigned char c = static_cast<unsigned char>(text_[i]);
    if (problem.kind == LineProblem::none && depth >= 0 && kQuiet[c] != 0) {  // the fast path
      const size_t size = text_.size();
      unsigned char q = kQuiet[c];
      do {
        if (q == 1) unary_run = 0;
        if (++i == size) break;
        q = kQuiet[static_cast<unsigned char>(text_[i])];
      } while (q != 0);
      continue;
    }
    size_t n = utf8_sequence_length(text_, i);
    if (problem.kind == LineProblem::none) {
      if (n == 0) {
        problem = {LineProblem::invalid_utf8, i, 1};
      } else if (c < 0x20 && c != '\t' && c != '\r') {
        problem = {LineProblem::control_byte, i, 1};
      } else if (c == '%') {
        // A comment: the rest of the line is only checked for encoding.
        depth = -1000000;
      } else if (depth >= 0) {
        if (c == '(' || c == '[') ++depth;
        if (c == ')' || c == ']') --depth;
        if (c == '^') ++powers;
        if (c == '-' || c == '!') {
          ++unary_run;
        } else if (c != ' ' && c != '\t') {
          unary_run = 0;
        }
        if (depth > syntax::kMaxExprDepth || unary_run > syntax::kMaxExprDepth ||
            powers > syntax::kMaxExprDepth) {
          problem = {LineProblem::too_deep, i, 1};
        }
      }
    }
    i += (n == 0) ? 1 : n;
  }
  *line_end = (i < text_.size()) ? i + 1 : i;
  return problem;
}

void report_line_problem(support::DiagnosticEngine& diags, support::FileId file,
                         const LineProblem& p) {
  support::Span span{file, static_cast<uint32_t>(p.offset),
                     static_cast<uint32_t>(p.offset + p.length)};
  switch (p.kind) {
    case LineProblem::invalid_utf8:
      diags
          .emit(support::Code::invalid_utf8, span, "this line holds bytes that are not UTF-8 text",
                "invalid byte")
          .note("the line is skipped; is this a binary file?");
      break;
    case LineProblem::control_byte:
      diags
          .emit(support::Code::invalid_utf8, span, "this line holds a control character",
                "not text")
          .note("the line is skipped; is this a binary file?");
      break;
    case LineProblem::too_deep:
      diags
          .emit(support::Code::syntax_error, span, "expression nested too deeply",
                "nesting limit reached here")
          .note("at most " + std::to_string(syntax::kMaxExprDepth) +
                " nested parentheses, brackets, unary operators or `^` per line");
      break;
    case LineProblem::none:
      break;
  }
}

}  // namespace sinew::grammar
