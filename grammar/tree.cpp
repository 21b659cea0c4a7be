// Flat parse tree -> syntax tree. The tree's shape is fixed by rules.hpp and kept_rules;
// each function below handles one rule's node.
#include "grammar/internal/tree.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

namespace sinew::grammar {

using syntax::Expr;
using syntax::ExprKind;
using syntax::ExprPtr;

size_t NodeRef::child_count() const {
  size_t count = 0;
  for (NodeRef c : children()) {
    (void)c;
    ++count;
  }
  return count;
}

NodeRef NodeRef::child(size_t k) const {
  NodeRange::Iter it = children().begin();
  for (size_t i = 0; i < k; ++i) ++it;
  return *it;
}

void FailureTracker::record(const char* at, std::string_view what) {
  if (furthest == nullptr || at > furthest) {
    furthest = at;
    expected.clear();
  }
  if (at == furthest && std::find(expected.begin(), expected.end(), what) == expected.end()) {
    expected.push_back(what);
  }
}

namespace {
/// A plain decimal `[-]digits[.digits][e[+-]digits]` with at most 15 digits and a decimal
/// exponent within +-22: the mantissa and the power of ten are exact doubles, so one IEEE
/// multiply or divide gives the correctly rounded value, the same as std::from_chars.
bool fast_decimal(const char* p, const char* last, double& out) {
  const bool negative = p != last && *p == '-';
  if (negative) ++p;
  uint64_t mantissa = 0;
  int digits = 0, scale = 0;
  for (; p != last && *p >= '0' && *p <= '9'; ++p, ++digits)
    mantissa = mantissa * 10 + static_cast<uint64_t>(*p - '0');
  if (p != last && *p == '.') {
    for (++p; p != last && *p >= '0' && *p <= '9'; ++p, ++digits, --scale)
      mantissa = mantissa * 10 + static_cast<uint64_t>(*p - '0');
  }
  if (digits == 0 || digits > 15) return false;
  if (p != last && (*p == 'e' || *p == 'E')) {
    ++p;
    const bool minus = p != last && *p == '-';
    if (p != last && (*p == '-' || *p == '+')) ++p;
    int exponent = 0;
    if (p == last) return false;
    for (; p != last && *p >= '0' && *p <= '9'; ++p) {
      exponent = exponent * 10 + (*p - '0');
      if (exponent > 400) return false;
    }
    scale += minus ? -exponent : exponent;
  }
  if (p != last || scale < -22 || scale > 22) return false;
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                      1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  double x = static_cast<double>(mantissa);
  x = scale >= 0 ? x * kPow10[scale] : x / kPow10[-scale];
  out = negative ? -x : x;
  return true;
}

/// Parses a number literal once, so that evaluating it (in every loop iteration) is a load.
void parse_number(Expr& e) {
  const char* first = e.text.data();
  const char* last = first + e.text.size();
  if (first != last && *first == '+') ++first;
  if (fast_decimal(first, last, e.number)) {
    e.number_state = syntax::NumberState::ok;
    return;
  }
  auto [ptr, ec] = std::from_chars(first, last, e.number);
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && !std::isfinite(e.number))) {
    e.number_state = syntax::NumberState::out_of_range;
  } else if (ec != std::errc() || ptr != last) {
    e.number_state = syntax::NumberState::invalid;
  } else {
    e.number_state = syntax::NumberState::ok;
  }
}

ExprPtr make(ExprKind kind, support::Span span, std::string text = {}) {
  auto e = std::make_unique<Expr>();
  e->kind = kind;
  e->span = span;
  e->text = std::move(text);
  return e;
}
}  // namespace

ExprPtr TreeConverter::name_ref(NodeRef n) const {
  ExprPtr e;
  for (NodeRef c : n.children()) {
    if (!e) {  // the leading identifier
      e = make(ExprKind::name, span(c), c.str());
      continue;
    }
    support::Span whole{file_, e->span.begin, c.end()};
    NodeRef inner = c.child(0);
    if (c.is<rules::index_suffix>()) {
      ExprPtr idx = make(ExprKind::index, whole);
      idx->operands.push_back(std::move(e));
      idx->operands.push_back(expr(inner));
      e = std::move(idx);
    } else {
      ExprPtr mem = make(ExprKind::member, whole, inner.str());
      mem->operands.push_back(std::move(e));
      e = std::move(mem);
    }
  }
  return e;
}

ExprPtr TreeConverter::primary(NodeRef n) const {
  if (n.is<rules::num_lit>()) {
    ExprPtr e;
    for (NodeRef c : n.children()) {
      if (!e) {
        e = make(ExprKind::number, span(n), c.str());
        parse_number(*e);
      } else {
        e->unit = c.str();
        e->unit_span = span(c);
      }
    }
    return e;
  }
  if (n.is<rules::string_lit>()) {
    std::string_view s = n.view();
    return make(ExprKind::string, span(n), std::string(s.substr(1, s.size() - 2)));
  }
  if (n.is<rules::bool_lit>()) return make(ExprKind::boolean, span(n), n.str());
  if (n.is<rules::name_ref>()) return name_ref(n);
  if (n.is<rules::call>()) {
    ExprPtr e;
    for (NodeRef c : n.children()) {
      if (!e) {
        e = make(ExprKind::call, span(n), c.str());
      } else {
        e->operands.push_back(expr(c));
      }
    }
    return e;
  }
  // paren: expressions, then an optional unit.
  ExprPtr e = make(ExprKind::paren, span(n));
  for (NodeRef c : n.children()) {
    if (c.is<rules::unit>()) {
      e->unit = c.str();
      e->unit_span = span(c);
    } else {
      e->operands.push_back(expr(c));
    }
  }
  if (e->operands.size() > 1) e->kind = ExprKind::tuple;
  if (e->kind == ExprKind::paren && e->unit.empty()) {
    ExprPtr inner = std::move(e->operands[0]);
    inner->span = e->span;  // carets cover the parentheses too
    return inner;
  }
  return e;
}

// Children alternate operand, operator, operand, ...: folded to the left.
ExprPtr TreeConverter::fold_binary(NodeRef n) const {
  ExprPtr lhs;
  std::string_view op;
  for (NodeRef c : n.children()) {
    if (!lhs) {
      lhs = expr(c);
    } else if (op.empty()) {
      op = c.view();
    } else {
      ExprPtr rhs = expr(c);
      ExprPtr bin = make(ExprKind::binary, support::Span{file_, lhs->span.begin, rhs->span.end},
                         std::string(op));
      bin->operands.push_back(std::move(lhs));
      bin->operands.push_back(std::move(rhs));
      lhs = std::move(bin);
      op = {};
    }
  }
  return lhs;
}

ExprPtr TreeConverter::expr(NodeRef n) const {
  if (n.is<rules::unary>()) {
    NodeRef first = n.child(0);
    if (n.child_count() == 1) return expr(first);
    ExprPtr e = make(ExprKind::unary, span(n), first.str());
    e->operands.push_back(expr(n.child(1)));
    return e;
  }
  if (n.is<rules::power>() || n.is<rules::mul_expr>() || n.is<rules::add_expr>() ||
      n.is<rules::cmp_expr>() || n.is<rules::and_expr>() || n.is<rules::expr>()) {
    return fold_binary(n);
  }
  return primary(n);
}

syntax::Arg TreeConverter::argument(NodeRef n) const {
  syntax::Arg a;
  a.span = span(n);
  if (n.is<rules::flag>() || n.is<rules::keyword_arg>()) {
    NodeRef key = n.child(0);
    a.is_flag = n.is<rules::flag>();
    a.key = key.str();
    a.key_span = span(key);
    if (!a.is_flag) a.value = expr(n.child(1));
  } else {
    a.value = expr(n);
  }
  return a;
}

void TreeConverter::fill_args(NodeRef n, size_t first, syntax::Stmt& s) const {
  size_t i = 0;
  for (NodeRef c : n.children())
    if (i++ >= first) s.args.push_back(argument(c));
}

namespace {
void set_name(syntax::Stmt& s, NodeRef n, const TreeConverter& c) {
  s.name = n.str();
  s.name_span = c.span(n);
}
}  // namespace

void TreeConverter::stmt(NodeRef n, syntax::Stmt& s) const {
  using syntax::StmtKind;
  s.span = span(n);
  if (n.is<rules::decl>()) {
    s.kind = StmtKind::decl;
    s.target = name_ref(n.child(0));
    NodeRef head = n.child(1);
    s.head = head.str();
    s.head_span = span(head);
    s.args.reserve(n.child_count() - 2);
    fill_args(n, 2, s);
  } else if (n.is<rules::command>()) {
    s.kind = StmtKind::command;
    NodeRef head = n.child(0);
    s.head = head.str();
    s.head_span = span(head);
    fill_args(n, 1, s);
  } else if (n.is<rules::let_stmt>() || n.is<rules::param_stmt>()) {
    s.kind = n.is<rules::let_stmt>() ? StmtKind::let : StmtKind::param;
    set_name(s, n.child(0), *this);
    s.value = expr(n.child(1));
  } else if (n.is<rules::variant_stmt>()) {
    s.kind = StmtKind::variant;
    size_t i = 0;
    for (NodeRef c : n.children()) {
      if (i++ == 0) {
        set_name(s, c, *this);
      } else {
        s.choices.push_back(c.str());
        s.choice_spans.push_back(span(c));
      }
    }
  } else if (n.is<rules::for_head>()) {
    s.kind = StmtKind::for_loop;
    set_name(s, n.child(0), *this);
    s.value = expr(n.child(1));
    s.to = expr(n.child(2));
  } else if (n.is<rules::if_head>()) {
    s.kind = StmtKind::if_block;
    s.value = expr(n.child(0));
  } else if (n.is<rules::case_head>()) {
    s.kind = StmtKind::case_block;
    NodeRef ref = n.child(0);
    set_name(s, ref.child(0), *this);  // the base name; `target` has the indices
    if (ref.child_count() > 1) s.target = name_ref(ref);
  } else if (n.is<rules::submodel_head>()) {
    s.kind = StmtKind::submodel;
    sub_items(n, s);
  }
}

void TreeConverter::sub_items(NodeRef n, syntax::Stmt& s) const {
  size_t i = 0;
  for (NodeRef c : n.children()) {
    if (i++ == 0) {
      set_name(s, c, *this);
      continue;
    }
    syntax::SubItem item;
    item.span = span(c);
    if (c.is<rules::sub_param>()) {
      item.name = c.child(0).str();
      item.value = expr(c.child(1));
    } else {
      item.name = c.str();
    }
    s.items.push_back(std::move(item));
  }
}

}  // namespace sinew::grammar
