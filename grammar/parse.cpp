// The parse driver: the one TU that instantiates PEGTL's parse<>. It feeds the file to the
// grammar one unit at a time, assembles `{ }` blocks, and on a syntax error reports it and
// resumes at the next line, so every syntax error of a file is reported in one run.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <optional>
#include <string>

#include "grammar/encoding.hpp"
#include "grammar/internal/fast_path.hpp"
#include "grammar/internal/tree.hpp"
#include "grammar/syntax.hpp"

namespace sinew::grammar {
namespace {

using support::Code;
using support::Span;
namespace pegtl = tao::pegtl;

std::string describe_found(std::string_view text, size_t at) {
  if (at >= text.size()) return "end of file";
  char c = text[at];
  if (c == '\n' || c == '\r') return "end of line";
  size_t end = at;
  auto word_char = [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
  };
  while (end < text.size() && word_char(text[end]) && end - at < 32) ++end;
  // A character outside ASCII is shown whole (`é`, not its first byte); the line was checked
  // for UTF-8 before the grammar saw it, so a sequence is valid here (else one byte).
  if (end == at) end = at + std::max<size_t>(1, utf8_sequence_length(text, at));
  return "`" + std::string(text.substr(at, end - at)) + "`";
}

std::string join_expected(const std::vector<std::string_view>& expected) {
  std::string out;
  for (size_t i = 0; i < expected.size(); ++i) {
    if (i > 0) out += (i + 1 == expected.size()) ? " or " : ", ";
    out += expected[i];
  }
  return out;
}

size_t count_lines(std::string_view text) {
  size_t lines = 1;
  const char* end = text.data() + text.size();
  for (const char* p = text.data(); p != end; ++p, ++lines) {
    p = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
    if (!p) break;
  }
  return lines;
}

bool is_operator(int32_t rule) {
  return rule == kRuleId<rules::op_pow> || rule == kRuleId<rules::op_mul> ||
         rule == kRuleId<rules::op_add> || rule == kRuleId<rules::op_cmp> ||
         rule == kRuleId<rules::op_and> || rule == kRuleId<rules::op_or> ||
         rule == kRuleId<rules::op_neg> || rule == kRuleId<rules::index_suffix> ||
         rule == kRuleId<rules::member_suffix>;
}

// A unit with more operators than kMaxOperators is reported and dropped before it becomes a
// syntax tree whose depth could exhaust the stack of the passes that walk it.
bool too_many_operators(const FlatTree& tree, support::FileId file,
                        support::DiagnosticEngine& diags) {
  int count = 0;
  for (const FlatNode& n : tree.nodes) {
    if (!is_operator(n.rule) || ++count <= syntax::kMaxOperators) continue;
    const std::string limit = std::to_string(syntax::kMaxOperators);
    diags
        .emit(Code::syntax_error, Span{file, n.begin, n.end},
              "this statement has more than " + limit + " operators", "operator limit reached here")
        .note("a chain of operators nests as deep as it is long; at most " + limit +
              " operators, indexes and members are allowed in one statement")
        .help("split the expression with `let`: `let a = ...` then `let x = a + ...`");
    return true;
  }
  return false;
}

struct Block {
  syntax::Stmt stmt;
  bool in_else = false;
  bool chained = false;  ///< opened by `else if`: its `}` also closes the enclosing `if`
};

class Driver {
 public:
  Driver(support::FileId file, const support::SourceManager& sm, support::DiagnosticEngine& d,
         syntax::File& out)
      : file_(file),
        text_(sm.file(file).text()),
        path_(sm.file(file).path()),
        diags_(d),
        out_(out) {}

  bool run();

 private:
  void parse_unit();
  void report_failure(const FailureTracker& t);
  void skip_line();
  void add(syntax::Stmt s);
  syntax::Stmt& add_slot();
  void open_block(syntax::Stmt s, bool chained = false);
  void close_block(NodeRef n);
  Span at(size_t begin, size_t end) const {
    return Span{file_, static_cast<uint32_t>(begin), static_cast<uint32_t>(end)};
  }

  support::FileId file_;
  std::string_view text_;
  std::string path_;
  support::DiagnosticEngine& diags_;
  syntax::File& out_;
  std::vector<Block> blocks_;
  FlatTree tree_;           // reused by every unit
  FailureTracker tracker_;  // reused by every unit
  size_t pos_ = 0;
  size_t checked_line_end_ = 0;  // lines before this offset passed the nesting pre-check
  size_t levels_ = 0;            // open blocks not opened by `else if` (the nesting depth)
  /// Open blocks dropped beyond the limits, innermost last; true for one opened by `else if`
  /// (its `}` also closes the block it continues).
  std::vector<bool> dropped_;
  /// Where the last unmatched `}` was reported: more on the same line are not reported again
  /// (a line of 10^5 `}` was 10^5 errors, each rendering a 100 KB line).
  size_t unmatched_close_ = std::string_view::npos;
  bool ok_ = true;
};

namespace {

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// `norm (x)`: the name of a would-be call separated by blanks from the `(` at `at`, if any.
std::optional<std::string> name_before_paren(std::string_view text, size_t at) {
  if (at >= text.size() || text[at] != '(') return std::nullopt;
  size_t end = at;
  while (end > 0 && (text[end - 1] == ' ' || text[end - 1] == '\t')) --end;
  if (end == at) return std::nullopt;
  size_t begin = end;
  while (begin > 0 && is_word_char(text[begin - 1])) --begin;
  if (begin == end || std::isdigit(static_cast<unsigned char>(text[begin]))) return std::nullopt;
  return std::string(text.substr(begin, end - begin));
}

// `J2 = JOINT 10 0 0 1 ((`, `J[i] = ...`, `let x = ...`: the name a line at `at` assigns, if any.
std::optional<std::string> assigned_name(std::string_view text, size_t at) {
  auto skip_blanks = [&] {
    while (at < text.size() && (text[at] == ' ' || text[at] == '\t')) ++at;
  };
  auto word = [&] {
    size_t begin = at;
    while (at < text.size() && is_word_char(text[at])) ++at;
    return text.substr(begin, at - begin);
  };
  skip_blanks();
  std::string_view name = word();
  if (name == "let" || name == "param") {
    skip_blanks();
    name = word();
  }
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return std::nullopt;
  size_t eq = text.find_first_of("=\n", at);
  if (eq == std::string_view::npos || text[eq] != '=' ||
      (eq + 1 < text.size() && text[eq + 1] == '='))
    return std::nullopt;
  return std::string(name);
}

// The root name of a declaration's target: `J` of `J[i]`, `radial` of `radial.A`.
std::string root_name(const syntax::Expr& e) {
  const syntax::Expr* at = &e;
  while ((at->kind == syntax::ExprKind::index || at->kind == syntax::ExprKind::member) &&
         !at->operands.empty())
    at = at->operands[0].get();
  return at->kind == syntax::ExprKind::name ? at->text : std::string();
}

void collect_defined_names(const syntax::Stmt& s, std::vector<std::string>& out) {
  if (s.target) out.push_back(root_name(*s.target));
  if (!s.name.empty() && s.kind != syntax::StmtKind::for_loop) out.push_back(s.name);
  for (const auto& b : s.body) collect_defined_names(b, out);
  for (const auto& b : s.else_body) collect_defined_names(b, out);
}

}  // namespace

bool Driver::run() {
  out_.file = file_;
  out_.stmts.reserve(count_lines(text_));
  LineChecker lines(text_);
  // A UTF-8 byte-order mark is not text (SourceManager::load drops it from files; a buffer
  // added in memory may still hold one).
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
  while (pos_ < text_.size()) {
    if (pos_ >= checked_line_end_) {
      LineProblem problem = lines.check(pos_, &checked_line_end_);
      if (problem.kind != LineProblem::none) {
        report_line_problem(diags_, file_, problem);
        ok_ = false;
        pos_ = checked_line_end_;
        continue;
      }
    }
    parse_unit();
  }
  for (auto it = blocks_.rbegin(); it != blocks_.rend(); ++it) {
    if (it->chained) continue;  // the `if` it continues is reported
    diags_.emit(Code::syntax_error, it->stmt.span, "this block is never closed", "opened here")
        .help("add a `}` to close it");
    ok_ = false;
  }
  // A block never closed swallowed the rest of the file, so its body is not what the user
  // meant: drop it, and keep the names it defines from being reported as unknown later.
  while (!blocks_.empty()) {
    syntax::Stmt s = std::move(blocks_.back().stmt);
    blocks_.pop_back();
    collect_defined_names(s, out_.broken_names);
  }
  return ok_;
}

void Driver::parse_unit() {
  pegtl::memory_input<pegtl::tracking_mode::lazy, pegtl::eol::lf_crlf, const char*> in(
      text_.data() + pos_, text_.data() + text_.size(), path_.c_str());
  tracker_.clear();
  tree_.reset(text_.data());
  tree_.tracker = &tracker_;
  size_t end = pos_;
  bool matched = fast_path_enabled() && scan_plain_decl(text_, pos_, tree_, &end);
  const bool fast = matched;  // a plain netlist line has no operators
  if (!matched) {
    try {
      matched = pegtl::parse<rules::unit_rule, pegtl::nothing, flat_control>(in, tree_);
    } catch (const std::exception&) {
      matched = false;
    }
    end = static_cast<size_t>(in.current() - text_.data());
  }
  if (!matched || end <= pos_) {
    report_failure(tracker_);
    if (auto name = assigned_name(text_, pos_)) out_.broken_names.push_back(std::move(*name));
    skip_line();
    return;
  }
  pos_ = end;
  if (!fast && too_many_operators(tree_, file_, diags_)) {
    ok_ = false;
    return;
  }
  TreeConverter conv(file_);
  for (NodeRef child : top_level(tree_)) {
    if (child.is<rules::block_close>()) {
      close_block(child);
      continue;
    }
    bool is_block = child.is<rules::for_head>() || child.is<rules::if_head>() ||
                    child.is<rules::case_head>() || child.is<rules::submodel_head>();
    if (is_block) {
      open_block(conv.stmt(child));
    } else {
      conv.stmt(child, add_slot());  // built where it stays: no move of a Stmt
    }
  }
}

void Driver::report_failure(const FailureTracker& t) {
  ok_ = false;
  size_t where = t.furthest ? static_cast<size_t>(t.furthest - text_.data()) : pos_;
  // Start the caret on the first non-blank character.
  while (where < text_.size() && (text_[where] == ' ' || text_[where] == '\t')) ++where;
  std::string found = describe_found(text_, where);
  size_t len = (found.size() > 2 && found[0] == '`') ? found.size() - 2 : 1;
  if (where >= text_.size() || text_[where] == '\n' || text_[where] == '\r') len = 0;
  std::string message = "unexpected " + found;
  auto b = diags_.emit(
      Code::syntax_error, at(where, where + len), message,
      t.expected.empty() ? std::string("not valid here") : "expected " + join_expected(t.expected));
  if (auto name = name_before_paren(text_, where))
    b.help("a call takes its arguments with no space before `(`: write `" + *name + "(...)`");
}

void Driver::skip_line() {
  size_t nl = text_.find('\n', pos_);
  pos_ = (nl == std::string_view::npos) ? text_.size() : nl + 1;
}

syntax::Stmt& Driver::add_slot() {
  if (blocks_.empty()) return out_.stmts.emplace_back();
  Block& b = blocks_.back();
  return (b.in_else ? b.stmt.else_body : b.stmt.body).emplace_back();
}

void Driver::add(syntax::Stmt s) {
  if (blocks_.empty()) {
    out_.stmts.push_back(std::move(s));
    return;
  }
  Block& b = blocks_.back();
  (b.in_else ? b.stmt.else_body : b.stmt.body).push_back(std::move(s));
}

// An `else if` continues its `if` at the same nesting level: a flat chain of any length up to
// kMaxTreeDepth links is one level.
void Driver::open_block(syntax::Stmt s, bool chained) {
  const bool too_deep = !chained && static_cast<int>(levels_) >= syntax::kMaxBlockDepth;
  if (too_deep || static_cast<int>(blocks_.size()) >= syntax::kMaxTreeDepth) {
    // Reported once; deeper blocks are only counted (their `}` match), never nested, so the
    // tree stays as shallow as the limit and no later pass can run out of stack.
    if (dropped_.empty()) {
      auto b = diags_.emit(
          Code::syntax_error, s.span,
          too_deep ? "blocks are nested too deeply" : "this `else if` chain is too long",
          "this block");
      if (too_deep)
        b.note("at most " + std::to_string(syntax::kMaxBlockDepth) + " nested blocks are allowed");
      else
        b.note("at most " + std::to_string(syntax::kMaxTreeDepth) +
               " `if` and `else if` blocks may be open at once");
    }
    dropped_.push_back(chained);
    ok_ = false;
    return;
  }
  levels_ += !chained;
  blocks_.push_back(Block{std::move(s), false, chained});
}

void Driver::close_block(NodeRef n) {
  TreeConverter conv(file_);
  Span close = conv.span(n);
  bool has_else = n.has_children();
  bool chained = true;
  if (!dropped_.empty()) {  // closes (or continues with `else`) a block that was dropped
    if (has_else) {
      if (n.child(0).has_children()) dropped_.push_back(true);  // its `else if`
      return;
    }
    while (chained && !dropped_.empty()) {
      chained = dropped_.back();
      dropped_.pop_back();
    }
    if (!chained) return;  // else: it also closes the kept `if` the dropped `else if` continued
  }
  if (blocks_.empty()) {
    ok_ = false;
    const bool same_line = unmatched_close_ != std::string_view::npos &&
                           text_.find('\n', unmatched_close_) >= close.begin;
    if (same_line) return;
    unmatched_close_ = close.begin;
    diags_.emit(Code::syntax_error, Span{file_, close.begin, close.begin + 1}, "unexpected `}`",
                "no block is open here");
    return;
  }
  Block& top = blocks_.back();
  if (has_else) {
    if (top.stmt.kind != syntax::StmtKind::if_block || top.in_else) {
      diags_.emit(Code::syntax_error, conv.span(n.child(0)), "`else` without `if`",
                  "this block is not an `if`");
      ok_ = false;
    }
    top.in_else = true;
    top.stmt.has_else = true;
    NodeRef else_node = n.child(0);
    if (else_node.has_children())  // `else if`: a nested `if` in the else branch
      open_block(conv.stmt(else_node.child(0)), true);
    return;
  }
  while (chained && !blocks_.empty()) {
    chained = blocks_.back().chained;
    levels_ -= !chained;
    blocks_.back().stmt.close_span = Span{file_, close.begin, close.begin + 1};
    syntax::Stmt s = std::move(blocks_.back().stmt);
    blocks_.pop_back();
    add(std::move(s));
  }
}

}  // namespace

bool parse(support::FileId file, const support::SourceManager& sm, support::DiagnosticEngine& diags,
           syntax::File& out) {
  Driver d(file, sm, diags, out);
  return d.run();
}

syntax::ExprPtr parse_expression(support::FileId file, const support::SourceManager& sm,
                                 support::DiagnosticEngine& diags) {
  std::string_view text = sm.file(file).text();
  LineChecker lines(text);
  size_t line_end = 0;
  LineProblem problem = lines.check(0, &line_end);
  if (problem.kind != LineProblem::none) {
    report_line_problem(diags, file, problem);
    return nullptr;
  }
  using whole = pegtl::seq<rules::pad, rules::expr, rules::pad, pegtl::eof>;
  pegtl::memory_input<pegtl::tracking_mode::lazy, pegtl::eol::lf_crlf, const char*> in(
      text.data(), text.data() + text.size(), sm.file(file).path().c_str());
  FlatTree tree;
  tree.reset(text.data());
  bool matched = false;
  try {
    matched = pegtl::parse<whole, pegtl::nothing, flat_control>(in, tree);
  } catch (const std::exception&) {
    matched = false;
  }
  if (matched && too_many_operators(tree, file, diags)) return nullptr;
  if (!matched || tree.nodes.empty()) {
    diags.emit(Code::syntax_error, Span{file, 0, static_cast<uint32_t>(text.size())}, "not a value",
               "expected a value such as `12 mm`");
    return nullptr;
  }
  return TreeConverter(file).expr(*top_level(tree).begin());
}

}  // namespace sinew::grammar
