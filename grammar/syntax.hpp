// The syntax tree: what the text says, with a byte span on every piece; no meaning yet
// (names are unresolved, numbers are their literal text, units are spellings).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "support/diagnostics.hpp"
#include "support/source.hpp"

namespace sinew::syntax {

using support::Span;

enum class ExprKind {
  number,   ///< text = literal ("1e+009"); unit = spelling or empty
  boolean,  ///< text = "true" | "false"
  string,   ///< text = contents without quotes (escapes kept as written)
  name,     ///< text = identifier
  index,    ///< operands = {base, index}: `J[i]`
  member,   ///< operands = {base}; text = member: `radial.A`
  unary,    ///< text = "-" | "!"; operands = {x}
  binary,   ///< text = operator; operands = {lhs, rhs}
  call,     ///< text = function; operands = arguments
  tuple,    ///< operands = elements (>= 2); unit = spelling or empty
  paren,    ///< operands = {x}; unit = spelling (only kept when a unit follows `( )`)
};

/// What the parser made of a number literal's text (std::from_chars, a leading `+` skipped).
enum class NumberState : uint8_t { unparsed, ok, out_of_range, invalid };

struct Expr {
  ExprKind kind = ExprKind::number;
  NumberState number_state = NumberState::unparsed;  ///< number: set by the parser
  double number = 0;                                 ///< number: the value when `ok`
  Span span;
  std::string text;
  std::string unit;
  Span unit_span;
  std::vector<std::unique_ptr<Expr>> operands;

  /// Expressions are carved from chunks (grammar/expr_alloc.cpp): a large netlist holds
  /// millions, built once and freed together.
  static void* operator new(size_t size);
  static void operator delete(void* p, size_t size) noexcept;
};
using ExprPtr = std::unique_ptr<Expr>;

/// A statement argument: positional (`key` empty), `key=value`, or a `/FLAG`.
struct Arg {
  std::string key;  ///< keyword argument name; for flags the flag name
  Span key_span;
  bool is_flag = false;
  ExprPtr value;  ///< null for flags
  Span span;      ///< the whole argument
};

enum class StmtKind {
  decl,        ///< target = head args...   (JOINT, BONE, ..., NODE, SPHERE, an instance)
  command,     ///< head args...            (report, mode, force, length, activation, load, import)
  let,         ///< let name = value
  param,       ///< param name = value
  variant,     ///< variant name = choices[0] | choices[1] ...
  for_loop,    ///< for name in from..to { body }
  if_block,    ///< if value { body } else { else_body }
  case_block,  ///< case name { body }, case name[i] { body }
  submodel,    ///< submodel name(ports, params) { body }
};

struct SubItem {  ///< a submodel port (value null) or a parameter with its default
  std::string name;
  Span span;
  ExprPtr value;
};

struct Stmt {
  StmtKind kind = StmtKind::decl;
  Span span;         ///< the statement (for blocks: the header)
  ExprPtr target;    ///< decl: the defined name (`J1`, `J[i]`); case: an indexed name `w[i]`
  std::string head;  ///< decl: the kind word as written; command: the command word
  Span head_span;
  std::string name;  ///< let/param/variant/for/case/submodel
  Span name_span;
  std::vector<Arg> args;
  ExprPtr value;                     ///< let/param value, if condition, for start
  ExprPtr to;                        ///< for: end (inclusive)
  std::vector<std::string> choices;  ///< variant
  std::vector<Span> choice_spans;
  std::vector<SubItem> items;  ///< submodel ports and parameters, in order
  std::vector<Stmt> body, else_body;
  bool has_else = false;
  Span close_span;  ///< the closing `}` of a block
};

struct File {
  support::FileId file;
  std::vector<Stmt> stmts;
  /// Names that statements lost to a syntax error would have defined (a line that did not
  /// parse, the body of a block never closed): their uses are not reported again.
  std::vector<std::string> broken_names;
};

/// Nesting limits: deeper input is a syntax error, never a stack overflow.
inline constexpr int kMaxBlockDepth = 64;
/// The tree depth of open blocks, `else if` links included: a chain `if .. {} else if .. {}`
/// is one level of nesting (one `}` closes it), but each link is an `if` inside the previous
/// one's `else`, which the later passes walk recursively: 64 levels of instances, each this deep,
/// stay within the stack budget of docs/robustness.md.
inline constexpr int kMaxTreeDepth = 256;
inline constexpr int kMaxExprDepth = 64;
/// Operators, `[i]` and `.member` in one statement: a chain of them makes a tree as deep as it
/// is long (`1 + 1 + ...`), which every later pass walks recursively.
inline constexpr int kMaxOperators = 256;

}  // namespace sinew::syntax

namespace sinew::grammar {

/// Parses `file` of `sm` into `out`, reporting every syntax error (E01xx) to `diags`; recovers
/// by skipping to the next line. Returns false when any syntax error was reported (the
/// statements that did parse are still in `out`).
bool parse(support::FileId file, const support::SourceManager& sm, support::DiagnosticEngine& diags,
           syntax::File& out);

/// Parses a single expression (a `--set` value); nullptr and an E0100 when it is not one.
syntax::ExprPtr parse_expression(support::FileId file, const support::SourceManager& sm,
                                 support::DiagnosticEngine& diags);

}  // namespace sinew::grammar
