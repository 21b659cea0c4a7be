// Law constructors: `linear()`, `tension_linear()`, `toe_linear(e_toe, shape)`,
// `exponential(a, b)`, `table((e, T), ...)`, `force_source(F)`, `length_actuator()`,
// `hill(F_max, L_opt, width, passive_k [, activation])`. Parameters map onto ir::Law::params as
// documented in ir/model.hpp and docs/language.md.
#include "frontend/eval.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Expr;

namespace {
// The valid domain of one law argument. The runtime has no fallback for a value outside it
// (it used to replace some by defaults silently), so the frontend rejects it here (E0206).
enum class Domain : uint8_t { positive, non_negative, unit_interval };
struct ArgSig {
  const char* name;  ///< as in docs/language.md
  Dim dim;
  Domain domain;
};
struct LawSig {
  const char* name;
  ir::LawKind kind;
  size_t min_args, max_args;
  ArgSig args[5];
};
const LawSig kLaws[] = {
    {"linear", ir::LawKind::linear, 0, 0, {}},
    {"tension_linear", ir::LawKind::tension_linear, 0, 0, {}},
    {"length_actuator", ir::LawKind::length_actuator, 0, 0, {}},
    {"toe_linear",
     ir::LawKind::toe_linear,
     0,
     2,
     {{"e_toe", dims::none, Domain::positive}, {"shape", dims::none, Domain::positive}}},
    {"exponential",
     ir::LawKind::exponential,
     2,
     2,
     {{"a", dims::force, Domain::positive}, {"b", dims::none, Domain::positive}}},
    {"force_source", ir::LawKind::force_source, 0, 1, {{"F", dims::force, Domain::non_negative}}},
    {"hill",
     ir::LawKind::hill,
     2,
     5,
     {{"F_max", dims::force, Domain::positive},
      {"L_opt", dims::length, Domain::positive},
      {"width", dims::none, Domain::positive},
      {"passive_k", dims::none, Domain::non_negative},
      {"activation", dims::none, Domain::unit_interval}}},
    {"table", ir::LawKind::table, 1, 1000000, {}},  // two points at least: below
};

/// True when `x` lies in the argument's domain; otherwise reports E0206 at `at`, stating the domain.
bool in_domain(support::DiagnosticEngine& diags, const LawSig& law, const ArgSig& arg,
               const Expr& at, double x) {
  const char* rule = nullptr;
  const char* label = nullptr;
  switch (arg.domain) {
    case Domain::positive:
      if (x > 0) return true;
      rule = "> 0";
      label = x == 0 ? "is zero" : "is negative";
      break;
    case Domain::non_negative:
      if (x >= 0) return true;
      rule = ">= 0";
      label = "is negative";
      break;
    case Domain::unit_interval:
      if (x >= 0 && x <= 1) return true;
      rule = "between 0 and 1";
      label = "out of range";
      break;
  }
  diags.emit(Code::non_positive, at.span,
             std::string("`") + arg.name + "` of `" + law.name + "` must be " + rule,
             label)
      .note(std::string("the domain of `") + law.name + "` is documented in docs/language.md, §5");
  return false;
}
}  // namespace

std::optional<Value> Evaluator::eval_law(const Expr& e, bool* known) {
  const LawSig* sig = nullptr;
  for (const LawSig& l : kLaws)
    if (e.text == l.name) sig = &l;
  *known = sig != nullptr;
  if (!sig) return std::nullopt;
  size_t n = e.operands.size();
  if (n < sig->min_args || n > sig->max_args) {
    diags_.emit(Code::wrong_function_arity, e.span,
                "`" + e.text + "` takes " + std::to_string(sig->min_args) +
                    (sig->max_args != sig->min_args
                         ? " to " + std::to_string(std::min<size_t>(sig->max_args, 5))
                         : "") +
                    " arguments, not " + std::to_string(n),
                "wrong number of arguments");
    return std::nullopt;
  }
  Value v;
  v.kind = Value::Kind::law;
  v.law.kind = sig->kind;
  if (sig->kind == ir::LawKind::table) {
    if (n < 2) {
      diags_.emit(Code::wrong_function_arity, e.span,
                  "a `table` law needs at least two points, not " + std::to_string(n),
                  "one point")
          .note("a single point gives a tension that does not change with length: no stiffness");
      return std::nullopt;
    }
    double last = -1e300;
    for (const auto& p : e.operands) {
      if (p->kind != syntax::ExprKind::tuple || p->operands.size() != 2) {
        diags_.emit(Code::wrong_type, p->span, "a table point is `(strain, tension)`",
                    "not a point");
        return std::nullopt;
      }
      auto strain = scalar(*p->operands[0], dims::none, "", "a strain");
      auto tension = scalar(*p->operands[1], dims::force, "N", "a tension");
      if (!strain || !tension) return std::nullopt;
      if (*strain <= last) {
        diags_.emit(Code::non_positive, p->operands[0]->span, "table strains must increase",
                    "not above the previous point");
        return std::nullopt;
      }
      if (*tension < 0) {
        diags_
            .emit(Code::non_positive, p->operands[1]->span,
                  "a `table` law's tensions must be >= 0 (it only pulls)", "is negative")
            .note("the domain of `table` is documented in docs/language.md, §5");
        return std::nullopt;
      }
      last = *strain;
      v.law.points.push_back({*strain, *tension});
    }
    return v;
  }
  for (size_t i = 0; i < n; ++i) {
    auto x = scalar(*e.operands[i], sig->args[i].dim, "", "a law parameter");
    if (!x) return std::nullopt;
    if (!in_domain(diags_, *sig, sig->args[i], *e.operands[i], *x)) return std::nullopt;
    v.law.params.push_back(*x);
  }
  if (sig->kind == ir::LawKind::toe_linear && v.law.params.empty()) v.law.params = {0.02, 0.874};
  if (sig->kind == ir::LawKind::toe_linear && v.law.params.size() == 1)
    v.law.params.push_back(0.874);
  return v;
}

}  // namespace sinew::frontend
