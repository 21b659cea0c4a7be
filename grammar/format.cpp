#include "grammar/format.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <vector>

namespace sinew::grammar {
namespace {

// The tokens of one line, as the grammar (internal/rules.hpp) splits it.
enum class Tok {
  ident,
  number,
  unit,
  string,
  flag,
  comment,
  op,     // + - * / ^ == != <= >= < > && || ! | =
  range,  // ..
  open,   // ( [
  close,  // ) ]
  comma,
  semi,
  dot,
  brace_open,
  brace_close,
  other
};

struct Token {
  Tok kind;
  std::string_view text;
  std::string_view blank_before;  // the blanks in the source before it
  bool unary = false;             // op: a prefix `-` or `!`
  bool keyword = false;           // op: the `=` of a keyword argument (`contact=Y`)
};

// Units, longest spelling first, as the grammar tries them; a unit is a whole word.
constexpr std::array<std::string_view, 15> kUnits = {
    "N/mm^2", "N/mm\xC2\xB2", "N/mm2", "N/mm", "kN", "N",   "mm", "cm",
    "m",      "GPa",          "MPa",   "kPa",  "Pa", "deg", "rad"};

constexpr std::array<std::string_view, 7> kCommands = {"report",     "mode", "force", "length",
                                                       "activation", "load", "import"};

bool ident_first(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool digit(char c) { return c >= '0' && c <= '9'; }
bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

bool is_command(std::string_view w) {
  for (auto c : kCommands)
    if (c == w) return true;
  return false;
}

// What a statement is, as far as its layout needs to know.
enum class Stmt { none, let, variant, decl, command, head, other };

// The statement a line's tokens belong to, and where in it the scan is.
struct State {
  Stmt stmt = Stmt::none;
  int depth = 0;            // ( and [ on this line
  bool after_eq = false;    // the statement's `=` has been read
  bool after_kind = false;  // decl: the kind word has been read

  bool args() const {
    return depth == 0 && ((stmt == Stmt::decl && after_kind) || stmt == Stmt::command);
  }
  bool expr() const { return depth > 0 || (stmt == Stmt::let && after_eq) || stmt == Stmt::head; }
};

bool operand(const Token* t) {
  if (!t) return false;
  return t->kind == Tok::ident || t->kind == Tok::number || t->kind == Tok::unit ||
         t->kind == Tok::string || t->kind == Tok::close;
}

class LineLexer {
 public:
  explicit LineLexer(std::string_view line) : s_(line) {}

  std::vector<Token> run() {
    while (true) {
      size_t start = i_;
      while (i_ < s_.size() && blank(s_[i_])) ++i_;
      if (i_ >= s_.size()) break;
      std::string_view ws = s_.substr(start, i_ - start);
      Token t = next(ws);
      t.blank_before = ws;
      t.keyword = t.kind == Tok::op && t.text == "=" && state_.args();
      step(t);
      out_.push_back(t);
      if (t.kind == Tok::number || (t.kind == Tok::close && t.text == ")")) unit_after();
    }
    return std::move(out_);
  }

 private:
  const Token* last() const { return out_.empty() ? nullptr : &out_.back(); }

  Token make(Tok k, size_t n) {
    Token t{k, s_.substr(i_, n), {}};
    i_ += n;
    return t;
  }

  size_t number_length(size_t at) const {
    size_t j = at;
    if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
    while (j < s_.size() && digit(s_[j])) ++j;
    if (j + 1 < s_.size() && s_[j] == '.' && digit(s_[j + 1])) {
      ++j;
      while (j < s_.size() && digit(s_[j])) ++j;
    }
    if (j < s_.size() && (s_[j] == 'e' || s_[j] == 'E')) {
      size_t k = j + 1;
      if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
      if (k < s_.size() && digit(s_[k])) {
        while (k < s_.size() && digit(s_[k])) ++k;
        j = k;
      }
    }
    return j - at;
  }

  bool number_at(size_t j) const {
    return j < s_.size() &&
           (digit(s_[j]) || (s_[j] == '.' && j + 1 < s_.size() && digit(s_[j + 1])));
  }

  // A sign is part of a number unless it follows an operand in an expression (`a -2` is a
  // subtraction there; in an argument list, `1 -2` is two arguments).
  bool sign_of_number(std::string_view ws) const {
    if (!number_at(i_ + 1)) return false;
    return !operand(last()) || (state_.args() && !ws.empty());
  }

  Token next(std::string_view ws) {
    const char c = s_[i_];
    const char d = i_ + 1 < s_.size() ? s_[i_ + 1] : '\0';
    if (c == '%') return make(Tok::comment, s_.size() - i_);
    if (c == '"') return make(Tok::string, string_length());
    if (number_at(i_)) return make(Tok::number, number_length(i_));
    if ((c == '+' || c == '-') && sign_of_number(ws)) return make(Tok::number, number_length(i_));
    if (ident_first(c)) {
      size_t j = i_;
      while (j < s_.size() && ident_char(s_[j])) ++j;
      return make(Tok::ident, j - i_);
    }
    if (c == '/' && state_.args() && ident_first(d)) {
      size_t j = i_ + 1;
      while (j < s_.size() && ident_char(s_[j])) ++j;
      return make(Tok::flag, j - i_);
    }
    if (c == '.' && d == '.') return make(Tok::range, 2);
    static constexpr std::array<std::string_view, 6> two = {"==", "!=", "<=", ">=", "&&", "||"};
    for (auto op : two)
      if (s_.substr(i_, 2) == op) return make(Tok::op, 2);
    switch (c) {
      case '(':
      case '[':
        return make(Tok::open, 1);
      case ')':
      case ']':
        return make(Tok::close, 1);
      case ',':
        return make(Tok::comma, 1);
      case ';':
        return make(Tok::semi, 1);
      case '.':
        return make(Tok::dot, 1);
      case '{':
        return make(Tok::brace_open, 1);
      case '}':
        return make(Tok::brace_close, 1);
      case '+':
      case '-':
      case '*':
      case '/':
      case '^':
      case '<':
      case '>':
      case '!':
      case '|':
      case '=': {
        Token t = make(Tok::op, 1);
        t.unary = (c == '-' || c == '!') && !operand(last());
        return t;
      }
      default:
        return make(Tok::other, 1);
    }
  }

  size_t string_length() const {
    size_t j = i_ + 1;
    while (j < s_.size() && s_[j] != '"') j += s_[j] == '\\' && j + 1 < s_.size() ? 2 : 1;
    return (j < s_.size() ? j + 1 : j) - i_;
  }

  // A unit right after a number or a `)`, with or without blanks between.
  void unit_after() {
    size_t j = i_;
    while (j < s_.size() && blank(s_[j])) ++j;
    for (auto u : kUnits) {
      if (s_.substr(j, u.size()) != u) continue;
      if (j + u.size() < s_.size() && ident_char(s_[j + u.size()])) return;
      Token t{Tok::unit, s_.substr(j, u.size()), s_.substr(i_, j - i_)};
      i_ = j + u.size();
      out_.push_back(t);
      return;
    }
  }

  // The statement state after token `t`.
  void step(const Token& t) {
    State& st = state_;
    if (t.kind == Tok::semi || t.kind == Tok::brace_open || t.kind == Tok::brace_close) {
      st = State{};
      if (t.kind == Tok::brace_close) st.stmt = Stmt::other;  // `} else ...` continues the line
      return;
    }
    if (t.kind == Tok::open) ++st.depth;
    if (t.kind == Tok::close && st.depth > 0) --st.depth;
    if (st.stmt == Stmt::none || (st.stmt == Stmt::other && t.text == "else")) {
      start(t);
      return;
    }
    if (st.stmt == Stmt::other && t.text == "if") st.stmt = Stmt::head;
    if (t.kind == Tok::op && t.text == "=" && st.depth == 0 && !st.after_eq &&
        st.stmt != Stmt::command) {
      st.after_eq = true;
      return;
    }
    if (st.stmt == Stmt::decl && st.after_eq && !st.after_kind && t.kind == Tok::ident)
      st.after_kind = true;
  }

  void start(const Token& t) {
    State& st = state_;
    const std::string_view w = t.text;
    if (t.kind != Tok::ident) {
      st.stmt = Stmt::other;
    } else if (w == "let" || w == "param") {
      st.stmt = Stmt::let;
    } else if (w == "variant") {
      st.stmt = Stmt::variant;
    } else if (w == "for" || w == "if") {
      st.stmt = Stmt::head;
    } else if (w == "case" || w == "submodel" || w == "else") {
      st.stmt = Stmt::other;
    } else if (is_command(w)) {
      st.stmt = Stmt::command;
    } else {
      st.stmt = Stmt::decl;
    }
  }

  std::string_view s_;
  size_t i_ = 0;
  State state_;
  std::vector<Token> out_;
};

bool tight_before(const Token& t) {
  return t.kind == Tok::close || t.kind == Tok::comma || t.kind == Tok::semi ||
         t.kind == Tok::dot || t.kind == Tok::range || (t.kind == Tok::op && t.text == "^");
}
bool tight_after(const Token& t) {
  return t.kind == Tok::open || t.kind == Tok::dot || t.kind == Tok::range ||
         (t.kind == Tok::op && (t.unary || t.text == "^"));
}

// Operators spaced on both sides: every binary operator of an expression, the statement's
// `=`, a submodel parameter's `=`, a variant's `|`. A keyword argument's `=` is tight.
bool spaced_op(const Token& t) {
  return t.kind == Tok::op && !t.unary && t.text != "^" && !t.keyword;
}

std::string layout_line(std::string_view line) {
  LineLexer lexer(line);
  std::vector<Token> toks = lexer.run();
  std::string out;
  for (size_t k = 0; k < toks.size(); ++k) {
    const Token& t = toks[k];
    if (k > 0) {
      const Token& p = toks[k - 1];
      std::string_view gap = " ";
      if (t.kind == Tok::comment) {
        gap = t.blank_before.empty() ? std::string_view(" ") : t.blank_before;
      } else if (p.kind == Tok::comma || p.kind == Tok::semi) {
        gap = " ";
      } else if (tight_before(t) || tight_after(p) || t.keyword || p.keyword) {
        gap = "";
      } else if (t.kind == Tok::open && t.text == "[") {
        gap = t.blank_before.empty() ? "" : " ";
      } else if (spaced_op(t) || spaced_op(p) || t.kind == Tok::brace_open ||
                 p.kind == Tok::brace_close) {
        gap = " ";
      } else {
        gap = t.blank_before.empty() ? "" : " ";
      }
      out += gap;
    }
    if (t.kind == Tok::comment) {
      std::string_view c = t.text;
      while (!c.empty() && blank(c.back())) c.remove_suffix(1);
      out += c;
    } else {
      out += t.text;
    }
  }
  return out;
}

}  // namespace

std::string format_source(std::string_view text) {
  std::string out;
  int depth = 0;
  bool blank_pending = false, any = false;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view raw = text.substr(pos, end - pos);
    pos = end + 1;
    std::string body = layout_line(raw);
    if (body.empty()) {
      blank_pending = any;
      if (end == text.size()) break;
      continue;
    }
    int opens = 0, closes_first = body[0] == '}' ? 1 : 0;
    {
      LineLexer lx(body);
      for (const Token& t : lx.run()) {
        if (t.kind == Tok::brace_open) ++opens;
        if (t.kind == Tok::brace_close) --opens;
      }
    }
    if (blank_pending) out += '\n';
    blank_pending = false;
    const int indent = std::max(0, depth - closes_first);
    out.append(static_cast<size_t>(indent) * 2, ' ');
    out += body;
    out += '\n';
    any = true;
    depth = std::max(0, depth + opens);
    if (end == text.size()) break;
  }
  return out;
}

}  // namespace sinew::grammar
