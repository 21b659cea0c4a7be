#include "lint/suppress.hpp"

#include <string>
#include <string_view>

namespace sinew::lint {
namespace {

// Every warning code and name, the candidates for "did you mean".
std::vector<std::string> warning_names() {
  std::vector<std::string> out;
  for (const auto& info : support::all_codes()) {
    if (info.default_severity != support::Severity::warning) continue;
    out.emplace_back(info.code);
    out.emplace_back(info.name);
  }
  return out;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Offset of the comment marker that opens the directive, or npos.
size_t directive_start(std::string_view line, size_t at) {
  for (size_t i = at; i-- > 0;) {
    if (line[i] == '%' || line[i] == '#') return i;
    if (line[i] == '/' && i > 0 && line[i - 1] == '/') return i - 1;
    if (!is_space(line[i])) return std::string_view::npos;
  }
  return std::string_view::npos;
}

}  // namespace

void Suppressions::scan(const std::vector<support::FileId>& files, const support::SourceManager& sm,
                        support::DiagnosticEngine& diags) {
  for (support::FileId file : files)
    if (file.valid() && static_cast<size_t>(file.value) < sm.size()) scan_file(file, sm, diags);
}

void Suppressions::scan_file(support::FileId file, const support::SourceManager& sm,
                             support::DiagnosticEngine& diags) {
  const support::SourceFile& f = sm.file(file);
  std::string_view text = f.text();
  static const std::vector<std::string> candidates = warning_names();
  size_t line_begin = 0;
  for (uint32_t line = 1; line_begin <= text.size(); ++line) {
    size_t nl = text.find('\n', line_begin);
    size_t line_end = nl == std::string_view::npos ? text.size() : nl;
    std::string_view l = text.substr(line_begin, line_end - line_begin);
    size_t tag = l.find("sinew:");
    size_t marker = tag == std::string_view::npos ? tag : directive_start(l, tag);
    if (marker != std::string_view::npos) {
      size_t p = tag + 6;
      while (p < l.size() && is_space(l[p])) ++p;
      bool whole_file = l.substr(p).starts_with("allow-file(");
      bool this_line = !whole_file && l.substr(p).starts_with("allow(");
      if (whole_file || this_line) {
        p = l.find('(', p) + 1;
        // A directive alone on its line also covers the next line.
        bool alone = l.substr(0, marker).find_first_not_of(" \t\r") == std::string_view::npos;
        while (p < l.size() && l[p] != ')') {
          while (p < l.size() && (is_space(l[p]) || l[p] == ',')) ++p;
          size_t q = p;
          while (q < l.size() && !is_space(l[q]) && l[q] != ',' && l[q] != ')') ++q;
          if (q == p) break;
          std::string_view word = l.substr(p, q - p);
          auto code = support::find_code(word);
          if (code && support::code_info(*code).default_severity == support::Severity::warning) {
            if (whole_file)
              by_file_[file.value].insert(*code);
            else {
              by_line_[{file.value, line}].insert(*code);
              if (alone) by_line_[{file.value, line + 1}].insert(*code);
            }
          } else {
            support::Span span{file, static_cast<uint32_t>(line_begin + p),
                               static_cast<uint32_t>(line_begin + q)};
            auto b = diags.emit(support::Code::lint_unknown_code, span,
                                "unknown lint code `" + std::string(word) + "` in suppression",
                                code ? "an error cannot be allowed" : "not a warning code");
            if (auto near = support::closest_name(word, candidates))
              b.help("did you mean `" + *near + "`?");
          }
          p = q;
        }
      }
    }
    if (nl == std::string_view::npos) break;
    line_begin = nl + 1;
  }
}

bool Suppressions::allows(support::Code code, const support::Span& span,
                          const support::SourceManager& sm) const {
  if (!span.valid()) return false;
  if (auto it = by_file_.find(span.file.value); it != by_file_.end() && it->second.count(code))
    return true;
  uint32_t line = sm.file(span.file).line_col(span.begin).line;
  auto it = by_line_.find({span.file.value, line});
  return it != by_line_.end() && it->second.count(code) > 0;
}

}  // namespace sinew::lint
