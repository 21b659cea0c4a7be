// The fast path for plain netlist lines: `NAME = KIND arg arg ... /FLAG` where every argument
// is a bare name, a plain number or a flag. Such a line is scanned by hand into the very nodes
// the PEGTL grammar would build for it; anything else (units, keyword arguments, indices,
// parentheses, comments, `;`, keywords, ...) is left to the grammar, which also reports every
// error. So the fast path can only make a line cheaper, never change what it means.
#include <array>
#include <string_view>

#include "grammar/internal/fast_path.hpp"
#include "grammar/internal/tree.hpp"

namespace sinew::grammar {
namespace {

bool& fast_path_flag() {
  thread_local bool on = true;
  return on;
}

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
bool ident_first(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool digit(char c) { return c >= '0' && c <= '9'; }
bool ident_char(char c) { return ident_first(c) || digit(c); }

/// Words the grammar treats specially at the start of a line or as a value.
bool keyword(std::string_view w) {
  static constexpr std::array<std::string_view, 18> kWords{
      "let",  "param", "for",    "in",   "if",    "else",   "variant",    "submodel", "case",
      "true", "false", "report", "mode", "force", "length", "activation", "load",     "import"};
  static constexpr std::string_view kInitials = "lpfievsctrma";  // of the words above
  if (w.size() < 2 || w.size() > 10 || kInitials.find(w[0]) == std::string_view::npos) return false;
  for (std::string_view k : kWords)
    if (k == w) return true;
  return false;
}

/// Whether a unit spelling (as rules::unit matches it) starts at text[i].
bool unit_at(std::string_view text, size_t i) {
  static constexpr std::array<std::string_view, 15> kUnits{
      "N/mm^2", "N/mm\xC2\xB2", "N/mm2", "N/mm", "kN", "N",   "mm", "cm",
      "m",      "GPa",          "MPa",   "kPa",  "Pa", "deg", "rad"};
  static constexpr std::string_view kInitials = "NkmcGMPdr";  // of the spellings above
  if (kInitials.find(text[i]) == std::string_view::npos) return false;
  std::string_view rest = text.substr(i);
  for (std::string_view u : kUnits) {
    if (rest.substr(0, u.size()) != u) continue;
    if (u.size() == rest.size() || !ident_char(rest[u.size()])) return true;
  }
  return false;
}

size_t skip_ident(std::string_view text, size_t i) {
  while (i < text.size() && ident_char(text[i])) ++i;
  return i;
}

/// End of the number at text[i] as rules::number reads it, when num_lit would take exactly
/// that number (no unit after it, not glued to a name); 0 when the grammar must decide.
size_t plain_number(std::string_view text, size_t i) {
  const size_t n = text.size();
  if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
  const size_t mantissa = i;
  while (i < n && digit(text[i])) ++i;
  if (i + 1 < n && text[i] == '.' && digit(text[i + 1])) {
    i += 2;
    while (i < n && digit(text[i])) ++i;
  }
  if (i == mantissa) return 0;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    size_t k = i + 1;
    if (k < n && (text[k] == '+' || text[k] == '-')) ++k;
    if (k >= n || !digit(text[k])) return 0;
    while (k < n && digit(text[k])) ++k;
    i = k;
  }
  if (i < n && ident_char(text[i])) return 0;
  size_t k = i;
  while (k < n && blank(text[k])) ++k;
  if (k < n && unit_at(text, k)) return 0;
  return i;
}

class Builder {
 public:
  explicit Builder(FlatTree& t) : t_(t) {}
  template <class Rule>
  size_t open(size_t begin) {
    t_.nodes.push_back(FlatNode{kRuleId<Rule>, static_cast<uint32_t>(begin), 0, 1});
    return t_.nodes.size() - 1;
  }
  void close(size_t node, size_t end) {
    t_.nodes[node].end = static_cast<uint32_t>(end);
    t_.nodes[node].size = static_cast<uint32_t>(t_.nodes.size() - node);
  }
  template <class Outer, class Inner>
  void pair(size_t begin, size_t inner_begin, size_t end) {
    const size_t outer = open<Outer>(begin);
    close(open<Inner>(inner_begin), end);
    close(outer, end);
  }

 private:
  FlatTree& t_;
};

/// One argument at text[j] (after at least one blank); its end, or 0 to give up.
size_t argument(std::string_view text, size_t j, Builder& b) {
  const char c = text[j];
  if (c == '/') {
    if (j + 1 >= text.size() || !ident_first(text[j + 1])) return 0;
    const size_t end = skip_ident(text, j + 1);
    b.pair<rules::flag, rules::ident>(j, j + 1, end);
    return end;
  }
  if (ident_first(c)) {
    const size_t end = skip_ident(text, j);
    if (keyword(text.substr(j, end - j))) return 0;
    if (end < text.size() && (text[end] == '(' || text[end] == '[' || text[end] == '.')) return 0;
    size_t k = end;
    while (k < text.size() && blank(text[k])) ++k;
    if (k < text.size() && text[k] == '=') return 0;  // a keyword argument
    b.pair<rules::name_ref, rules::ident>(j, j, end);
    return end;
  }
  const size_t end = plain_number(text, j);
  if (end == 0) return 0;
  b.pair<rules::num_lit, rules::number>(j, j, end);
  return end;
}

}  // namespace

void set_fast_path(bool on) { fast_path_flag() = on; }
bool fast_path_enabled() { return fast_path_flag(); }

bool scan_plain_decl(std::string_view text, size_t pos, FlatTree& t, size_t* unit_end) {
  const size_t n = text.size();
  size_t i = pos;
  while (i < n && blank(text[i])) ++i;
  if (i >= n || !ident_first(text[i])) return false;
  const size_t name = i;
  i = skip_ident(text, i);
  if (keyword(text.substr(name, i - name))) return false;
  const size_t name_end = i;
  while (i < n && blank(text[i])) ++i;
  if (i >= n || text[i] != '=' || (i + 1 < n && text[i + 1] == '=')) return false;
  ++i;
  while (i < n && blank(text[i])) ++i;
  if (i >= n || !ident_first(text[i])) return false;
  const size_t kind = i;
  i = skip_ident(text, i);
  Builder b(t);
  const size_t decl = b.open<rules::decl>(name);
  b.pair<rules::name_ref, rules::ident>(name, name, name_end);
  b.close(b.open<rules::kind_word>(kind), i);
  size_t last = i;  // end of the last argument: the end of the declaration
  for (;;) {
    size_t j = i;
    while (j < n && blank(text[j])) ++j;
    if (j >= n || text[j] == '\n') {
      i = j;
      break;
    }
    const size_t end = j > i ? argument(text, j, b) : 0;
    if (end == 0) {
      t.nodes.clear();
      return false;
    }
    i = last = end;
  }
  b.close(decl, last);
  *unit_end = i < n ? i + 1 : n;
  return true;
}

}  // namespace sinew::grammar
