// Operators, functions and typed accessors of the evaluator.
#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>

#include "frontend/eval.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Expr;
using Kind = Value::Kind;

namespace {
bool is_num(const Value& v) { return v.kind == Kind::scalar; }
bool is_vec(const Value& v) { return v.kind == Kind::vector; }
ir::Vec3 scale(const ir::Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
}  // namespace

/// `variant == "text"` where the text is none of the variant's choices is always false (true
/// for `!=`): a typo such as "braced " that would silently pick the other branch. E0361.
bool Evaluator::known_choice(const Expr& e, const Value& a, const Value& b) {
  for (size_t side = 0; side < 2; ++side) {
    const Expr& text = *e.operands[1 - side];
    const int32_t index = (side == 0 ? a : b).variant;  // the value knows its variant
    if (text.kind != syntax::ExprKind::string || index < 0 || !variants_ ||
        static_cast<size_t>(index) >= variants_->size())
      continue;
    const ir::Variant& v = (*variants_)[static_cast<size_t>(index)];
    const std::string& s = (side == 0 ? b : a).s;
    if (std::find(v.choices.begin(), v.choices.end(), s) != v.choices.end()) continue;
    std::string list;
    for (const auto& c : v.choices) list += (list.empty() ? "`" : ", `") + c + "`";
    auto d = diags_.emit(Code::unknown_variant_choice, text.span,
                         "\"" + s + "\" is not a choice of variant `" + v.name + "`",
                         "never equal to it");
    d.note("its choices are " + list + ": the comparison would always be " +
           (e.text == "==" ? "false" : "true"));
    if (auto close = support::closest_name(s, v.choices))
      d.help("did you mean \"" + *close + "\"?");
    return false;
  }
  return true;
}

std::optional<Value> Evaluator::eval_binary(const Expr& e) {
  auto a = eval(*e.operands[0]);
  auto b = eval(*e.operands[1]);
  if (!a || !b) return std::nullopt;
  const std::string& op = e.text;
  if (op == "&&" || op == "||") {
    if (a->kind != Kind::boolean || b->kind != Kind::boolean) {
      diags_.emit(Code::wrong_type, e.span, "`" + op + "` needs two booleans", "here")
          .label(e.operands[0]->span, describe(*a))
          .label(e.operands[1]->span, describe(*b));
      return std::nullopt;
    }
    return Value::boolean(op == "&&" ? (a->b && b->b) : (a->b || b->b));
  }
  if (op == "==" || op == "!=" || op == "<" || op == ">" || op == "<=" || op == ">=") {
    if (a->kind == Kind::string && b->kind == Kind::string && (op == "==" || op == "!=")) {
      if (!known_choice(e, *a, *b)) return std::nullopt;
      return Value::boolean((a->s == b->s) == (op == "=="));
    }
    if (a->kind == Kind::boolean && b->kind == Kind::boolean && (op == "==" || op == "!="))
      return Value::boolean((a->b == b->b) == (op == "=="));
    if (!is_num(*a) || !is_num(*b)) {
      mismatch(e, "cannot compare " + describe(*a) + " with " + describe(*b), *a, *b);
      return std::nullopt;
    }
    if (a->dim != b->dim) {
      mismatch(e, "cannot compare " + describe(*a) + " with " + describe(*b), *a, *b);
      return std::nullopt;
    }
    double x = a->x, y = b->x;
    bool r = op == "=="   ? x == y
             : op == "!=" ? x != y
             : op == "<"  ? x < y
             : op == ">"  ? x > y
             : op == "<=" ? x <= y
                          : x >= y;
    return Value::boolean(r);
  }
  if (op == "+" || op == "-") {
    double s = op == "+" ? 1 : -1;
    if (a->kind != b->kind || (!is_num(*a) && !is_vec(*a)) || a->dim != b->dim) {
      mismatch(e,
               std::string("cannot ") + (op == "+" ? "add " : "subtract ") + describe(*b) +
                   (op == "+" ? " to " : " from ") + describe(*a),
               *a, *b);
      return std::nullopt;
    }
    if (is_num(*a)) return finite(e, Value::scalar(a->x + s * b->x, a->dim));
    return finite(
        e, Value::vector({a->v[0] + s * b->v[0], a->v[1] + s * b->v[1], a->v[2] + s * b->v[2]},
                         a->dim));
  }
  if (op == "*" || op == "/") {
    bool div = op == "/";
    Dim d = div ? a->dim / b->dim : a->dim * b->dim;
    if (is_num(*a) && is_num(*b)) {
      if (div && b->x == 0) {
        diags_.emit(Code::non_finite_value, e.operands[1]->span, "division by zero", "is zero");
        return std::nullopt;
      }
      return finite(e, Value::scalar(div ? a->x / b->x : a->x * b->x, d));
    }
    if (is_vec(*a) && is_num(*b)) {
      if (div && b->x == 0) {
        diags_.emit(Code::non_finite_value, e.operands[1]->span, "division by zero", "is zero");
        return std::nullopt;
      }
      return finite(e, Value::vector(scale(a->v, div ? 1 / b->x : b->x), d));
    }
    if (is_num(*a) && is_vec(*b) && !div) return finite(e, Value::vector(scale(b->v, a->x), d));
    diags_.emit(Code::wrong_type, e.span,
                "cannot " + std::string(div ? "divide " : "multiply ") + describe(*a) +
                    (div ? " by " : " and ") + describe(*b),
                "here");
    return std::nullopt;
  }
  // `^`: a plain-number exponent; dimensioned bases need an integer one.
  if (!is_num(*a) || !is_num(*b) || !b->dim.dimensionless()) {
    diags_.emit(Code::wrong_type, e.span, "`^` needs a number base and a plain-number exponent",
                describe(*a) + " ^ " + describe(*b));
    return std::nullopt;
  }
  double n = b->x;
  if (!a->dim.dimensionless()) {
    if (n != std::floor(n) || std::abs(n) > 8) {
      diags_.emit(Code::unit_mismatch, e.operands[1]->span,
                  "a " + dim_name(a->dim) + " can only be raised to a small integer power",
                  "not a small integer");
      return std::nullopt;
    }
  }
  int k = static_cast<int>(n);
  Dim d{a->dim.length * k, a->dim.force * k, a->dim.angle * k};
  return finite(e, Value::scalar(std::pow(a->x, n), d));
}

std::optional<Value> Evaluator::eval_tuple(const Expr& e) {
  if (e.operands.size() != 3) {
    diags_.emit(Code::wrong_type, e.span,
                "a vector has 3 components, this has " + std::to_string(e.operands.size()),
                "not a 3-vector");
    return std::nullopt;
  }
  // A plain 0 takes the dimension of the other components: `(0, -load, 0)` is a force when
  // `load` is one. Any other pair of components must agree.
  Value out = Value::vector({});
  std::optional<size_t> first_dimensioned;
  for (size_t i = 0; i < 3; ++i) {
    auto c = eval(*e.operands[i]);
    if (!c) return std::nullopt;
    if (!is_num(*c)) {
      diags_.emit(Code::wrong_type, e.operands[i]->span, "a vector component must be a number",
                  describe(*c));
      return std::nullopt;
    }
    out.v[i] = c->x;
    if (c->x == 0 && c->dim == Dim{}) continue;
    if (first_dimensioned && c->dim != out.dim) {
      diags_
          .emit(Code::unit_mismatch, e.operands[i]->span,
                "vector components must share one dimension", describe(*c))
          .label(e.operands[*first_dimensioned]->span, describe(Value::scalar(0, out.dim)));
      return std::nullopt;
    }
    if (!first_dimensioned) first_dimensioned = i;
    out.dim = c->dim;
  }
  return apply_unit(e, out);
}

}  // namespace sinew::frontend
