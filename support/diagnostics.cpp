#include "support/diagnostics.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <tuple>

namespace sinew::support {

std::string_view severity_name(Severity s) {
  switch (s) {
    case Severity::note:
      return "note";
    case Severity::help:
      return "help";
    case Severity::warning:
      return "warning";
    case Severity::error:
      return "error";
  }
  return "error";
}

const std::vector<CodeInfo>& all_codes() {
  static const std::vector<CodeInfo> codes = {
#define SINEW_CODE(id, code, name, sev, summary) {Code::id, code, name, Severity::sev, summary},
#include "support/codes.def"
#undef SINEW_CODE
  };
  return codes;
}

const CodeInfo& code_info(Code c) { return all_codes().at(static_cast<size_t>(c)); }

std::optional<Code> find_code(std::string_view code_or_name) {
  for (const auto& info : all_codes())
    if (info.code == code_or_name || info.name == code_or_name) return info.id;
  return std::nullopt;
}

const Label* Diagnostic::primary() const {
  for (const auto& l : labels)
    if (l.primary) return &l;
  return nullptr;
}

DiagnosticBuilder& DiagnosticBuilder::label(Span span, std::string text) {
  d_.labels.push_back({span, std::move(text), false});
  return *this;
}
DiagnosticBuilder& DiagnosticBuilder::note(std::string message, std::optional<Span> span) {
  d_.children.push_back({Severity::note, std::move(message), span});
  return *this;
}
DiagnosticBuilder& DiagnosticBuilder::help(std::string message, std::optional<Span> span) {
  d_.children.push_back({Severity::help, std::move(message), span});
  return *this;
}
DiagnosticBuilder& DiagnosticBuilder::fix(Span span, std::string replacement, std::string message) {
  d_.children.push_back({Severity::help, message, std::nullopt});
  d_.fixes.push_back({std::move(message), span, std::move(replacement)});
  return *this;
}
DiagnosticBuilder& DiagnosticBuilder::fix_if(Span span, std::string_view written,
                                             std::string replacement, std::string message) {
  bool same = false;
  if (engine_ && span.valid() && span.end >= span.begin) {
    std::string_view text = engine_->sources().file(span.file).text();
    same = span.end <= text.size() && text.substr(span.begin, span.end - span.begin) == written;
  }
  if (!same) return help(std::move(message));
  return fix(span, std::move(replacement), std::move(message));
}
void DiagnosticBuilder::commit() {
  if (!engine_) return;
  auto* e = engine_;
  engine_ = nullptr;
  e->add(std::move(d_));
}

DiagnosticBuilder DiagnosticEngine::emit(Code code, Span primary, std::string message,
                                         std::string label) {
  Diagnostic d{code, code_info(code).default_severity, std::move(message), {}, {}, false, {}};
  if (primary.valid()) d.labels.push_back({primary, std::move(label), true});
  return DiagnosticBuilder(this, std::move(d));
}

DiagnosticBuilder DiagnosticEngine::emit_global(Code code, std::string message) {
  return emit(code, Span{}, std::move(message));
}

namespace {

bool name_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}

// The message with every name in backticks cut to its last path component (`l[3].Y` -> `Y`,
// `a.b.T` -> `T`; `1.5` stays): the same statement reached through another instance says the
// same thing of its own copy, and is the same mistake.
std::string without_instance_paths(std::string_view m) {
  std::string out;
  bool quoted = false;
  size_t name = 0;  // where the current quoted name (or its last component) starts in `out`
  for (size_t i = 0; i < m.size(); ++i) {
    const char c = m[i];
    if (c == '`') {
      quoted = !quoted;
      out += c;
      name = out.size();
      continue;
    }
    if (quoted && c == '.' && name < out.size() && name_start(out[name]) && i + 1 < m.size() &&
        name_start(m[i + 1])) {
      out.resize(name);  // a path component: drop it with its dot
      continue;
    }
    out += c;
  }
  return out;
}

std::string fold_key(const Diagnostic& d) {
  std::string key = std::to_string(static_cast<int>(d.code)) + '/' +
                    std::to_string(static_cast<int>(d.severity)) + (d.suppressed ? "s/" : "/") +
                    without_instance_paths(d.message);
  for (const auto& l : d.labels)
    key += '\0' + std::to_string(l.span.file.value) + ':' + std::to_string(l.span.begin) + '-' +
           std::to_string(l.span.end) + ':' + l.text;
  return key;
}

// The first note of `repeat` that the first diagnostic does not have at the same place: what
// tells the repeat apart (usually its innermost "in loop `i = 2`" or "in instance" frame).
// A frame (a note with a span: the instance or loop) is preferred to a help or note that
// differs only because it names the repeat's own copy.
std::optional<std::string> distinguishing_note(const Diagnostic& first, const Diagnostic& repeat) {
  std::optional<std::string> other;
  for (size_t i = 0; i < repeat.children.size(); ++i) {
    const Child& c = repeat.children[i];
    if (i < first.children.size() && first.children[i].message == c.message) continue;
    if (c.span) return c.message;
    if (!other) other = c.message;
  }
  return other;
}

}  // namespace

bool DiagnosticEngine::fold(Diagnostic& d) {
  if (!d.primary()) return false;
  auto [it, fresh] = folds_.try_emplace(fold_key(d), Fold{diags_.size(), 0, {}, SIZE_MAX});
  if (fresh) return false;
  Fold& f = it->second;
  Diagnostic& first = diags_[f.index];
  ++f.repeats;
  if (f.where.size() < 3)
    if (auto note = distinguishing_note(first, d)) f.where.push_back(*note);
  std::string text = fmt::format("reported once: the same {} here {} more time{}",
                                 severity_name(d.severity), f.repeats, f.repeats == 1 ? "" : "s");
  if (!f.where.empty())
    text +=
        fmt::format(" ({}{})", fmt::join(f.where, "; "), f.repeats > f.where.size() ? "; ..." : "");
  if (f.note == SIZE_MAX) {  // after the plain notes, before the frames (which have spans)
    auto at = std::find_if(first.children.begin(), first.children.end(),
                           [](const Child& c) { return c.span.has_value(); });
    f.note = static_cast<size_t>(at - first.children.begin());
    first.children.insert(at, {Severity::note, std::move(text), std::nullopt});
  } else {
    first.children[f.note].message = std::move(text);
  }
  return true;
}

void DiagnosticEngine::add(Diagnostic d) {
  for (const auto& [c, sev] : policy_.overrides) {
    if (c != d.code) continue;
    if (!sev) return;  // disabled
    d.severity = *sev;
  }
  if (d.severity == Severity::warning && policy_.warnings_as_errors) d.severity = Severity::error;
  if (d.severity == Severity::error && error_limit_reached()) return;
  // Instantiation frames come last, innermost first.
  for (auto it = context_.rbegin(); it != context_.rend(); ++it) d.children.push_back(*it);
  if (fold(d)) return;
  if (!d.suppressed) {
    if (d.severity == Severity::error) ++errors_;
    if (d.severity == Severity::warning) ++warnings_;
  }
  diags_.push_back(std::move(d));
}

std::vector<Diagnostic> DiagnosticEngine::sorted() const {
  std::vector<Diagnostic> out = diags_;
  std::stable_sort(out.begin(), out.end(), [](const Diagnostic& a, const Diagnostic& b) {
    const Label* pa = a.primary();
    const Label* pb = b.primary();
    if (!pa || !pb) return pa == nullptr && pb != nullptr;  // global diagnostics first
    if (pa->span.file.value != pb->span.file.value)
      return pa->span.file.value < pb->span.file.value;
    return pa->span.begin < pb->span.begin;
  });
  return out;
}

void DiagnosticEngine::clear() {
  diags_.clear();
  folds_.clear();
  errors_ = warnings_ = 0;
}

size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment: insertions, deletions, substitutions and transpositions of two
  // neighbours each cost 1, so `FPD` is one edit from `FDP` (the commonest typo of all).
  std::vector<size_t> before(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        cur[j] = std::min(cur[j], before[j - 2] + 1);
    }
    std::swap(before, prev);
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

namespace {

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

// edit_distance(a, b) when it is at most `limit`, else limit + 1: only the band |i - j| <=
// limit is computed, and a row whose every entry exceeds the limit ends it. Candidates are
// scanned by the hundred thousand (every node of a generated model), so no allocation either.
size_t edit_distance_within(std::string_view a, std::string_view b, size_t limit) {
  const size_t far = limit + 1, n = b.size();
  if ((a.size() > n ? a.size() - n : n - a.size()) > limit) return far;
  thread_local std::vector<size_t> before, prev, cur;  // rows i - 2, i - 1, i
  before.resize(n + 1);
  prev.resize(n + 1);
  cur.resize(n + 1);
  for (size_t j = 0; j <= std::min(n, limit); ++j) prev[j] = j;
  if (limit + 1 <= n) prev[limit + 1] = far;
  for (size_t i = 1; i <= a.size(); ++i) {
    // Row i holds [lo, hi] and a `far` just outside it: all that row i + 1 and i + 2 read.
    const size_t lo = i > limit ? i - limit : 1, hi = std::min(n, i + limit);
    cur[lo - 1] = lo == 1 && i <= limit ? i : far;
    size_t row_min = cur[lo - 1];
    for (size_t j = lo; j <= hi; ++j) {
      size_t v =
          std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        v = std::min(v, before[j - 2] + 1);
      cur[j] = std::min(v, far);
      row_min = std::min(row_min, cur[j]);
    }
    if (hi + 1 <= n) cur[hi + 1] = far;
    if (row_min > limit) return far;
    std::swap(before, prev);
    std::swap(prev, cur);
  }
  return std::min(prev[n], far);
}

std::string sorted_letters(std::string_view s) {
  std::string out(s);
  std::sort(out.begin(), out.end());
  return out;
}

// The name as it may have been misread: case folded, and the look-alikes O/0 and l/I/1 made one.
std::string folded(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (c == 'o') c = '0';
    if (c == 'l' || c == 'i') c = '1';
  }
  return out;
}

}  // namespace

std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string>& candidates) {
  // A candidate that differs in case only (`c` for `C`, `--set n` for `N`) is the best guess.
  // Otherwise accept one within a third of the name's length (at least 1 edit, at most 3) that
  // keeps part of the name (`D` -> `A` is a guess, not a typo), and only the one closest: of
  // `J1`, `J2`, `J3` none is a better guess for `J4` than the others. Ties are broken by the
  // distance between the folded names (`E0O01` is `E0001`, not `E0101`).
  size_t limit = std::clamp<size_t>(name.size() / 3, 1, 3);
  if (limit >= name.size()) limit = name.size() - (name.empty() ? 0 : 1);
  const std::string name_folded = folded(name), name_sorted = sorted_letters(name);
  // (not a case-only match, edits, not an anagram, edits between the folded names)
  using Rank = std::tuple<int, size_t, int, size_t>;
  std::optional<std::string> best;
  Rank best_d{1, limit + 1, 1, 0};
  bool tie = false;
  for (const auto& c : candidates) {
    if (c == name) continue;
    const bool case_only = equal_ignoring_case(c, name);
    Rank d{case_only ? 0 : 1, case_only ? 0 : edit_distance_within(name, c, limit), 1, 0};
    if (!case_only && (std::get<1>(d) > limit || std::get<0>(best_d) == 0 ||
                       std::get<1>(d) > std::get<1>(best_d)))
      continue;
    std::get<2>(d) = sorted_letters(c) == name_sorted ? 0 : 1;  // `CB` is `BC`, not `AB`
    std::get<3>(d) = edit_distance(name_folded, folded(c));
    if (best && d == best_d) {
      tie = tie || *best != c;
      continue;
    }
    if (best && d > best_d) continue;
    best_d = d;
    best = c;
    tie = false;
  }
  return tie ? std::nullopt : best;
}

}  // namespace sinew::support
