// Built-in functions and the typed accessors (scalar in a slot, vector, integer, boolean).
#include <cctype>
#include <cmath>
#include <string_view>

#include "frontend/eval.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Expr;
using Kind = Value::Kind;

namespace {
const char* const kFunctions[] = {"sqrt", "abs",   "sin",  "cos", "tan",   "asin", "acos",
                                  "atan", "atan2", "min",  "max", "exp",   "log",  "floor",
                                  "ceil", "round", "norm", "dot", "cross", "hypot"};
const char* const kLaws[] = {"linear", "tension_linear", "toe_linear", "exponential",
                             "table",  "force_source",   "hill",       "length_actuator"};
}  // namespace

const char* builtin_kind(std::string_view name) {
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "pi") return "constant";  // eval_name reads `pi` in any case
  if (lower == "nan" || lower == "inf" || lower == "infinity") return "number word";
  if (name == "true" || name == "false") return "literal";
  for (const char* f : kFunctions)
    if (name == f) return "function";
  for (const char* l : kLaws)
    if (name == l) return "law";
  if (find_unit(name)) return "unit";
  return nullptr;
}

std::optional<Value> Evaluator::eval_call(const Expr& e) {
  const std::string& f = e.text;
  bool is_law = false;
  auto law = eval_law(e, &is_law);
  if (is_law) return law;
  std::vector<Value> args;
  for (const auto& a : e.operands) {
    auto v = eval(*a);
    if (!v) return std::nullopt;
    args.push_back(*v);
  }
  auto arity = [&](size_t n) {
    if (args.size() == n) return true;
    diags_.emit(Code::wrong_function_arity, e.span,
                "`" + f + "` takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") +
                    ", not " + std::to_string(args.size()),
                "wrong number of arguments");
    return false;
  };
  auto need = [&](size_t i, bool ok, const std::string& what) {
    if (ok) return true;
    diags_.emit(Code::unit_mismatch, e.operands[i]->span,
                "`" + f + "` needs " + what + ", not " + describe(args[i]), describe(args[i]));
    return false;
  };
  auto num = [&](size_t i) { return args[i].kind == Kind::scalar; };
  auto plain = [&](size_t i) { return num(i) && args[i].dim.dimensionless(); };
  auto angle = [&](size_t i) {
    return num(i) && (args[i].dim.dimensionless() || args[i].dim == dims::angle);
  };
  if (f == "sin" || f == "cos" || f == "tan") {
    if (!arity(1) || !need(0, angle(0), "an angle")) return std::nullopt;
    double x = args[0].x;
    return finite(e, Value::scalar(f == "sin"   ? std::sin(x)
                                   : f == "cos" ? std::cos(x)
                                                : std::tan(x)));
  }
  if (f == "asin" || f == "acos" || f == "atan" || f == "exp" || f == "log") {
    if (!arity(1) || !need(0, plain(0), "a plain number")) return std::nullopt;
    double x = args[0].x;
    double r = f == "asin"   ? std::asin(x)
               : f == "acos" ? std::acos(x)
               : f == "atan" ? std::atan(x)
               : f == "exp"  ? std::exp(x)
                             : std::log(x);
    return finite(e, Value::scalar(r, (f == "exp" || f == "log") ? dims::none : dims::angle));
  }
  if (f == "sqrt") {
    if (!arity(1) || !need(0, num(0), "a number")) return std::nullopt;
    Dim d = args[0].dim;
    if (d.length % 2 || d.force % 2 || d.angle % 2) {
      need(0, false, "a quantity with even exponents");
      return std::nullopt;
    }
    return finite(e, Value::scalar(std::sqrt(args[0].x), {d.length / 2, d.force / 2, d.angle / 2}));
  }
  // Rounding depends on the unit a value is written in (`floor(2.5 cm)` would round 25 mm):
  // only a plain number is rounded; `floor(x / 1 cm) * 1 cm` says which unit.
  if ((f == "floor" || f == "ceil" || f == "round") && args.size() == 1 && !plain(0)) {
    const Dim d = args[0].dim;
    const std::string unit = d == dims::angle ? "deg" : d.dimensionless() ? "" : internal_unit(d);
    auto b = diags_.emit(Code::unit_mismatch, e.operands[0]->span,
                         "`" + f + "` needs a plain number, not " + describe(args[0]),
                         describe(args[0]));
    if (num(0)) {
      b.note("its result would depend on the unit the value is written in")
          .help("divide by the unit to round in, and multiply back: `" + f + "(x / 1 " + unit +
                ") * 1 " + unit + "`");
    }
    return std::nullopt;
  }
  if (f == "abs" || f == "floor" || f == "ceil" || f == "round") {
    if (!arity(1) || !need(0, num(0), "a number")) return std::nullopt;
    double x = args[0].x;
    double r = f == "abs"     ? std::abs(x)
               : f == "floor" ? std::floor(x)
               : f == "ceil"  ? std::ceil(x)
                              : std::round(x);
    return Value::scalar(r, args[0].dim);
  }
  if (f == "atan2" || f == "hypot" || f == "min" || f == "max") {
    if (f != "min" && f != "max" && !arity(2)) return std::nullopt;
    if (args.empty()) return arity(2) ? std::nullopt : std::nullopt;
    for (size_t i = 0; i < args.size(); ++i) {
      if (!need(i, num(i) && args[i].dim == args[0].dim, "a " + dim_name(args[0].dim)))
        return std::nullopt;
    }
    if (f == "atan2")
      return finite(e, Value::scalar(std::atan2(args[0].x, args[1].x), dims::angle));
    if (f == "hypot")
      return finite(e, Value::scalar(std::hypot(args[0].x, args[1].x), args[0].dim));
    double r = args[0].x;
    for (const Value& v : args) r = f == "min" ? std::min(r, v.x) : std::max(r, v.x);
    return Value::scalar(r, args[0].dim);
  }
  if (f == "norm") {
    if (!arity(1) || !need(0, args[0].kind == Kind::vector, "a vector")) return std::nullopt;
    const auto& v = args[0].v;
    return finite(e,
                  Value::scalar(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), args[0].dim));
  }
  if (f == "dot" || f == "cross") {
    if (!arity(2) || !need(0, args[0].kind == Kind::vector, "a vector") ||
        !need(1, args[1].kind == Kind::vector, "a vector")) {
      return std::nullopt;
    }
    const auto& a = args[0].v;
    const auto& b = args[1].v;
    Dim d = args[0].dim * args[1].dim;
    if (f == "dot") return finite(e, Value::scalar(a[0] * b[0] + a[1] * b[1] + a[2] * b[2], d));
    return finite(e, Value::vector({a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                    a[0] * b[1] - a[1] * b[0]},
                                   d));
  }
  std::vector<std::string> names(std::begin(kFunctions), std::end(kFunctions));
  names.insert(names.end(), std::begin(kLaws), std::end(kLaws));
  auto b =
      diags_.emit(Code::unknown_function, e.span, "unknown function `" + f + "`", "not a function");
  if (auto close = support::closest_name(f, names)) b.help("did you mean `" + *close + "`?");
  return std::nullopt;
}

// ---- typed accessors -----------------------------------------------------------------------

std::optional<double> Evaluator::scalar(const Expr& e, Dim want, std::string_view bare_unit,
                                        std::string_view what) {
  // A plain number (a netlist's usual argument): no Value needed.
  if (e.kind == syntax::ExprKind::number && e.unit.empty() &&
      e.number_state == syntax::NumberState::ok) {
    if (!bare_unit.empty()) {
      auto u = find_unit(bare_unit);
      if (u && u->dim == want) return e.number * u->to_internal;
    }
    if (want.dimensionless()) return e.number;
  }
  auto v = eval(e);
  if (!v) return std::nullopt;
  if (v->kind != Kind::scalar) {
    diags_.emit(Code::wrong_type, e.span, std::string(what) + " must be a number", describe(*v));
    return std::nullopt;
  }
  if (v->dim.dimensionless() && !bare_unit.empty()) {
    auto u = find_unit(bare_unit);
    if (u && u->dim == want) return v->x * u->to_internal;
  }
  if (v->dim != want) {
    std::string expected = want.dimensionless() ? "a plain number" : "a " + dim_name(want);
    diags_
        .emit(Code::unit_mismatch, e.span,
              std::string(what) + " must be " + expected + ", not " + describe(*v), describe(*v))
        .help(want.dimensionless()
                  ? "remove the unit"
                  : "write it with a unit of " + dim_name(want) + ", e.g. `" +
                        (bare_unit.empty() ? internal_unit(want) : std::string(bare_unit)) + "`");
    return std::nullopt;
  }
  return v->x;
}

std::optional<ir::Vec3> Evaluator::vector(const Expr& e, Dim want, std::string_view bare_unit,
                                          std::string_view what) {
  auto v = eval(e);
  if (!v) return std::nullopt;
  if (v->kind != Kind::vector) {
    diags_.emit(Code::wrong_type, e.span, std::string(what) + " must be a vector `(x, y, z)`",
                describe(*v));
    return std::nullopt;
  }
  if (v->dim.dimensionless() && !bare_unit.empty()) {
    auto u = find_unit(bare_unit);
    if (u && u->dim == want) {
      for (double& c : v->v) c *= u->to_internal;
      return v->v;
    }
  }
  if (v->dim != want) {
    diags_.emit(Code::unit_mismatch, e.span,
                std::string(what) + " must be a vector of " +
                    (want.dimensionless() ? "plain numbers" : dim_name(want)) + ", not " +
                    describe(*v),
                describe(*v));
    return std::nullopt;
  }
  return v->v;
}

std::optional<long long> Evaluator::integer(const Expr& e, std::string_view what) {
  auto v = eval(e);
  if (!v) return std::nullopt;
  if (v->kind != Kind::scalar || !v->dim.dimensionless() || v->x != std::floor(v->x) ||
      std::abs(v->x) > 1e15) {
    diags_.emit(Code::bad_index, e.span, std::string(what) + " must be an integer", describe(*v));
    return std::nullopt;
  }
  return static_cast<long long>(v->x);
}

std::optional<bool> Evaluator::boolean(const Expr& e, std::string_view what) {
  auto v = eval(e);
  if (!v) return std::nullopt;
  if (v->kind != Kind::boolean) {
    diags_.emit(Code::wrong_type, e.span, std::string(what) + " must be a boolean", describe(*v));
    return std::nullopt;
  }
  return v->b;
}

}  // namespace sinew::frontend
