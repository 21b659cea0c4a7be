// Law constructors: `linear()`, `tension_linear()`, `toe_linear(e_toe, shape)`,
// `exponential(a, b)`, `table((e, T), ...)`, `force_source(F)`, `length_actuator()`,
// `hill(F_max, L_opt, width, passive_k [, activation])`. Parameters map onto ir::Law::params as
// documented in ir/model.hpp and docs/language.md.
#include "frontend/eval.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Expr;

namespace {
struct LawSig {
  const char* name;
  ir::LawKind kind;
  size_t min_args, max_args;
  Dim dims[5];
};
const LawSig kLaws[] = {
    {"linear", ir::LawKind::linear, 0, 0, {}},
    {"tension_linear", ir::LawKind::tension_linear, 0, 0, {}},
    {"length_actuator", ir::LawKind::length_actuator, 0, 0, {}},
    {"toe_linear", ir::LawKind::toe_linear, 0, 2, {dims::none, dims::none}},
    {"exponential", ir::LawKind::exponential, 2, 2, {dims::force, dims::none}},
    {"force_source", ir::LawKind::force_source, 0, 1, {dims::force}},
    {"hill",
     ir::LawKind::hill,
     2,
     5,
     {dims::force, dims::length, dims::none, dims::none, dims::none}},
    {"table", ir::LawKind::table, 1, 1000000, {}},
};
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
      last = *strain;
      v.law.points.push_back({*strain, *tension});
    }
    return v;
  }
  for (size_t i = 0; i < n; ++i) {
    auto x = scalar(*e.operands[i], sig->dims[i], "", "a law parameter");
    if (!x) return std::nullopt;
    v.law.params.push_back(*x);
  }
  if (sig->kind == ir::LawKind::toe_linear && v.law.params.empty()) v.law.params = {0.02, 0.874};
  if (sig->kind == ir::LawKind::toe_linear && v.law.params.size() == 1)
    v.law.params.push_back(0.874);
  return v;
}

}  // namespace sinew::frontend
