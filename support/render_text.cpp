#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "support/render.hpp"
#include "support/utf8.hpp"

namespace sinew::support {
namespace {

struct Style {
  bool on;
  std::string wrap(std::string_view code, std::string_view s) const {
    return on ? fmt::format("\x1b[{}m{}\x1b[0m", code, s) : std::string(s);
  }
};

std::string_view color_of(Severity s) {
  switch (s) {
    case Severity::error:
      return "1;31";
    case Severity::warning:
      return "1;33";
    case Severity::note:
      return "1;32";
    case Severity::help:
      return "1;36";
  }
  return "1";
}

// Makes one source line printable: a tab becomes a space, a control byte '?', a byte that is
// not UTF-8 U+FFFD (as the JSON renderer writes it; one code point, so the carets line up with
// count_code_points' columns), and lines longer than the window are cut around
// [col_lo, col_hi) (0-based code points). Returns the shown text and the code-point offset of
// its first character.
std::pair<std::string, uint32_t> display_line(std::string_view line, uint32_t col_lo,
                                              size_t width) {
  uint32_t total = count_code_points(line);
  uint32_t start = 0;
  if (total > width) start = col_lo > width / 4 ? col_lo - static_cast<uint32_t>(width / 4) : 0;
  std::string out;
  uint32_t cp = 0;
  for (size_t i = 0; i < line.size();) {
    auto c = static_cast<unsigned char>(line[i]);
    const size_t n = c < 0x80 ? 1 : utf8_length(line, i);
    ++cp;
    if (cp > start + width) break;
    if (cp > start) {
      if (n == 0)
        out += "\xEF\xBF\xBD";  // U+FFFD
      else if (c == '\t')
        out += ' ';
      else if (c < 0x20 || c == 0x7f)
        out += '?';
      else
        out.append(line, i, n);
    }
    i += n == 0 ? 1 : n;
  }
  if (start > 0) out = "..." + out;
  if (start + width < total) out += "...";
  return {out, start > 0 ? start - 3 : 0};
}

/// The source line last shown, so that a further label on it adds only its underline.
struct Shown {
  FileId file{};
  uint32_t line = 0;
  uint32_t shift = 0;
  bool valid = false;
};

void render_snippet(std::string& out, const Label& l, Severity sev, const SourceManager& sm,
                    const TextOptions& opt, const Style& st, size_t gutter, Shown* last = nullptr) {
  const SourceFile& f = sm.file(l.span.file);
  LineCol a = f.line_col(l.span.begin);
  LineCol b = f.line_col(l.span.end);
  std::string_view line = f.line_text(a.line);
  uint32_t line_len = count_code_points(line);
  uint32_t lo = a.column - 1;
  uint32_t hi = (b.line == a.line) ? b.column - 1 : line_len;
  if (hi <= lo) hi = lo + 1;
  auto [shown, shift] = display_line(line, lo, opt.max_line_width);
  std::string pad(gutter, ' ');
  std::string num = fmt::format("{:>{}}", a.line, gutter);
  const bool same = last && last->valid && last->file == l.span.file && last->line == a.line &&
                    last->shift == shift;
  if (!same) {
    out += fmt::format("{} {}\n", st.wrap("1;34", pad), st.wrap("1;34", "|"));
    out += fmt::format("{} {} {}\n", st.wrap("1;34", num), st.wrap("1;34", "|"), shown);
  }
  if (last) *last = Shown{l.span.file, a.line, shift, true};
  uint32_t from = lo >= shift ? lo - shift : 0;
  uint32_t len = std::min<uint32_t>(hi - lo, static_cast<uint32_t>(opt.max_line_width));
  std::string marks(len, l.primary ? '^' : '-');
  std::string text = l.text.empty() ? "" : " " + l.text;
  out += fmt::format("{} {} {}{}\n", st.wrap("1;34", pad), st.wrap("1;34", "|"),
                     std::string(from, ' '),
                     st.wrap(l.primary ? color_of(sev) : "1;34", marks + text));
}

std::string location(const Span& s, const SourceManager& sm) {
  const SourceFile& f = sm.file(s.file);
  LineCol lc = f.line_col(s.begin);
  return fmt::format("{}:{}:{}", f.path(), lc.line, lc.column);
}

size_t gutter_width(const Diagnostic& d, const SourceManager& sm) {
  uint32_t max_line = 1;
  for (const auto& l : d.labels)
    max_line = std::max(max_line, sm.file(l.span.file).line_col(l.span.begin).line);
  for (const auto& c : d.children)
    if (c.span) max_line = std::max(max_line, sm.file(c.span->file).line_col(c.span->begin).line);
  return fmt::format("{}", max_line).size();
}

}  // namespace

std::string render_text(const Diagnostic& d, const SourceManager& sm, const TextOptions& opt) {
  Style st{opt.color};
  std::string out;
  const CodeInfo& info = code_info(d.code);
  out += st.wrap(color_of(d.severity), fmt::format("{}[{}]", severity_name(d.severity), info.code));
  out += st.wrap("1", fmt::format(": {}\n", d.message));
  size_t gutter = gutter_width(d, sm);
  std::string pad(gutter, ' ');
  const Label* primary = d.primary();
  if (primary)
    out += fmt::format("{}{} {}\n", pad, st.wrap("1;34", "-->"), location(primary->span, sm));
  Shown last;
  if (primary) render_snippet(out, *primary, d.severity, sm, opt, st, gutter, &last);
  for (const auto& l : d.labels) {
    if (&l == primary) continue;
    if (l.span.file != primary->span.file) {
      out += fmt::format("{}{} {}\n", pad, st.wrap("1;34", "::"), location(l.span, sm));
      last.valid = false;
    }
    render_snippet(out, l, d.severity, sm, opt, st, gutter, &last);
  }
  if (primary && !d.children.empty()) out += fmt::format("{} {}\n", pad, st.wrap("1;34", "|"));
  for (const auto& c : d.children) {
    std::string head = st.wrap(color_of(c.level), std::string(severity_name(c.level)));
    if (c.span && c.span->valid()) {
      out += fmt::format("{}: {}\n", head, c.message);
      out += fmt::format("{}{} {}\n", pad, st.wrap("1;34", "-->"), location(*c.span, sm));
      render_snippet(out, Label{*c.span, "", true}, c.level, sm, opt, st, gutter);
    } else {
      out += fmt::format("{} {} {}: {}\n", pad, st.wrap("1;34", "="), head, c.message);
    }
  }
  return valid_utf8(out);  // a file name or a message may hold bytes that are not UTF-8
}

std::string render_text_all(const std::vector<Diagnostic>& ds, const SourceManager& sm,
                            const TextOptions& opt) {
  std::string out;
  size_t errors = 0, warnings = 0;
  std::map<int32_t, size_t> shown, hidden;  // errors per file
  for (const auto& d : ds) {
    if (d.suppressed) continue;
    errors += d.severity == Severity::error;
    warnings += d.severity == Severity::warning;
    const int32_t file = d.primary() ? d.primary()->span.file.value : -1;
    if (d.severity == Severity::error && opt.error_limit > 0 && ++shown[file] > opt.error_limit) {
      ++hidden[file];
      continue;
    }
    out += render_text(d, sm, opt);
    out += '\n';
  }
  for (const auto& [file, n] : hidden)
    out += fmt::format("note: {} more error{} in `{}` not shown (--error-limit {}; 0 shows all)\n",
                       n, n == 1 ? "" : "s",
                       file >= 0 && static_cast<size_t>(file) < sm.size()
                           ? valid_utf8(sm.file(FileId{file}).path())
                           : std::string("<unknown>"),
                       opt.error_limit);
  if (errors || warnings)
    out += fmt::format("{} error{}, {} warning{}\n", errors, errors == 1 ? "" : "s", warnings,
                       warnings == 1 ? "" : "s");
  return out;
}

}  // namespace sinew::support
