#include "frontend/eval.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

namespace sinew::frontend {

using support::Code;
using syntax::Expr;
using syntax::ExprKind;

std::string describe(const Value& v) {
  switch (v.kind) {
    case Value::Kind::scalar:
      return v.dim.dimensionless()  ? "a plain number"
             : v.dim == dims::angle ? "an angle"
                                    : "a " + dim_name(v.dim);
    case Value::Kind::vector:
      return v.dim.dimensionless() ? "a vector" : "a vector of " + dim_name(v.dim);
    case Value::Kind::boolean:
      return "a boolean";
    case Value::Kind::string:
      return "a string";
    case Value::Kind::law:
      return "a law";
  }
  return "a value";
}

std::string value_text(const Value& v) {
  auto with_unit = [&](std::string number) {
    std::string unit = v.dim.dimensionless() ? "" : internal_unit(v.dim);
    return unit.empty() ? number : number + " " + unit;
  };
  switch (v.kind) {
    case Value::Kind::scalar:
      return with_unit(fmt::format("{:g}", v.x));
    case Value::Kind::vector:
      return with_unit(fmt::format("({:g}, {:g}, {:g})", v.v[0], v.v[1], v.v[2]));
    case Value::Kind::boolean:
      return v.b ? "true" : "false";
    case Value::Kind::string:
      return "\"" + v.s + "\"";
    case Value::Kind::law:
      return "a law";
  }
  return "a value";
}

// ---- scopes --------------------------------------------------------------------------------

// A frame that grew past its first bucket array is replaced, not cleared, so that iterating it
// (the names offered by "did you mean") visits names in the same order as a fresh frame.
void Scopes::pop() {
  static const size_t fresh_buckets = [] {
    std::unordered_map<std::string, Binding> m;
    m.emplace("x", Binding{});
    return m.bucket_count();
  }();
  auto& frame = frames_[--depth_];
  if (frame.bucket_count() == fresh_buckets) {
    frame.clear();
  } else {
    frame = {};
  }
}

size_t Scopes::lowest_visible() const { return barriers_.empty() ? 0 : barriers_.back(); }

// Inside a submodel body (a barrier) only the body's scopes and the file's top level are seen.
Binding* Scopes::find(const std::string& name) {
  for (size_t i = depth_; i-- > lowest_visible();) {
    auto it = frames_[i].find(name);
    if (it != frames_[i].end()) return &it->second;
  }
  if (lowest_visible() > 0) {
    auto it = frames_[0].find(name);
    if (it != frames_[0].end()) return &it->second;
  }
  return nullptr;
}

Binding* Scopes::bind(const std::string& name, Binding b) {
  for (size_t i = depth_; i-- > lowest_visible();) {
    auto it = frames_[i].find(name);
    if (it != frames_[i].end()) return &it->second;
  }
  frames_[depth_ - 1].emplace(name, std::move(b));
  return nullptr;
}

std::vector<std::string> Scopes::visible_names() const {
  std::vector<std::string> out;
  if (lowest_visible() > 0)
    for (const auto& [name, b] : frames_[0]) out.push_back(name);
  for (size_t i = lowest_visible(); i < depth_; ++i)
    for (const auto& [name, b] : frames_[i]) out.push_back(name);
  return out;
}

// ---- evaluation ----------------------------------------------------------------------------

std::optional<double> Evaluator::literal(const Expr& e) {
  syntax::NumberState state = e.number_state;
  double x = e.number;
  if (state == syntax::NumberState::unparsed) {  // not from the parser: parse it here
    const std::string& t = e.text;
    const char* first = t.data();
    if (*first == '+') ++first;
    auto [ptr, ec] = std::from_chars(first, t.data() + t.size(), x);
    state = ec == std::errc::result_out_of_range || (ec == std::errc() && !std::isfinite(x))
                ? syntax::NumberState::out_of_range
            : ec != std::errc() || ptr != t.data() + t.size() ? syntax::NumberState::invalid
                                                              : syntax::NumberState::ok;
  }
  if (state == syntax::NumberState::out_of_range) {
    diags_.emit(Code::bad_number, e.span, "number `" + e.text + "` is out of range", "too large")
        .note("numbers must be finite double-precision values (|x| < 1.8e308)");
    return std::nullopt;
  }
  if (state == syntax::NumberState::invalid) {
    diags_.emit(Code::bad_number, e.span, "`" + e.text + "` is not a number", "not a number");
    return std::nullopt;
  }
  return x;
}

std::optional<Value> Evaluator::finite(const Expr& e, Value v) {
  bool ok = v.kind != Value::Kind::scalar ? true : std::isfinite(v.x);
  if (v.kind == Value::Kind::vector)
    ok = std::isfinite(v.v[0]) && std::isfinite(v.v[1]) && std::isfinite(v.v[2]);
  if (!ok) {
    diags_.emit(Code::non_finite_value, e.span, "this expression has no finite value",
                "evaluates to infinity or NaN");
    return std::nullopt;
  }
  return v;
}

std::optional<Value> Evaluator::apply_unit(const Expr& e, Value v) {
  if (e.unit.empty()) return v;
  auto u = find_unit(e.unit);
  if (!u) {  // the grammar only lets known spellings through
    diags_.emit(Code::internal_error, e.unit_span, "unit `" + e.unit + "` has no table entry");
    return std::nullopt;
  }
  if (v.kind == Value::Kind::scalar) {
    v.x *= u->to_internal;
  } else if (v.kind == Value::Kind::vector) {
    for (double& c : v.v) c *= u->to_internal;
  } else {
    diags_.emit(Code::wrong_type, e.span, "a unit can only follow a number or a vector",
                describe(v));
    return std::nullopt;
  }
  v.dim = v.dim * u->dim;
  return finite(e, v);
}

std::optional<Value> Evaluator::eval(const Expr& e) {
  switch (e.kind) {
    case ExprKind::number: {
      auto x = literal(e);
      if (!x) return std::nullopt;
      return apply_unit(e, Value::scalar(*x));
    }
    case ExprKind::boolean:
      return Value::boolean(e.text == "true");
    case ExprKind::string:
      return Value::string(e.text);
    case ExprKind::name:
      return eval_name(e);
    case ExprKind::index:
    case ExprKind::member:
      diags_.emit(Code::wrong_type, e.span,
                  "`" + std::string(e.text.empty() ? "" : e.text) +
                      "` names a node or element, not a value",
                  "expected a value");
      return std::nullopt;
    case ExprKind::unary:
      return eval_unary(e);
    case ExprKind::binary:
      return eval_binary(e);
    case ExprKind::call:
      return eval_call(e);
    case ExprKind::tuple:
      return eval_tuple(e);
    case ExprKind::paren: {
      auto v = eval(*e.operands[0]);
      if (!v) return std::nullopt;
      return apply_unit(e, *v);
    }
  }
  return std::nullopt;
}

std::optional<Value> Evaluator::eval_name(const Expr& e) {
  if (Binding* b = scopes_.find(e.text)) {
    b->used = true;
    if (b->failed) return std::nullopt;  // reported at its definition; no cascade
    if (b->is_param && params_ && b->index < params_->size()) (*params_)[b->index].used = true;
    if (b->is_variant && variants_ && b->index < variants_->size())
      (*variants_)[b->index].used = true;
    return b->value;
  }
  std::string lower;
  for (char c : e.text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "nan" || lower == "inf" || lower == "infinity") {
    diags_.emit(Code::bad_number, e.span, "`" + e.text + "` is not a number",
                "numbers must be finite");
    return std::nullopt;
  }
  if (lower == "pi") return Value::scalar(M_PI);
  if (later_) {
    auto it = later_->find(e.text);
    if (it != later_->end()) {
      diags_
          .emit(Code::use_before_definition, e.span,
                "`" + e.text + "` is used before its definition", "used here")
          .label(it->second, "defined later here")
          .help("move the definition above its first use");
      return std::nullopt;
    }
  }
  if (broken_ && broken_->count(e.text)) return std::nullopt;  // its definition failed
  auto b = diags_.emit(Code::unknown_name, e.span, "unknown name `" + e.text + "`", "not defined");
  if (auto close = support::closest_name(e.text, scopes_.visible_names()))
    b.fix_if(e.span, e.text, *close, "did you mean `" + *close + "`?");
  return std::nullopt;
}

void Evaluator::mismatch(const Expr& e, const std::string& message, const Value& a,
                         const Value& b) {
  diags_.emit(Code::unit_mismatch, e.span, message, "incompatible dimensions")
      .label(e.operands[0]->span, describe(a))
      .label(e.operands[1]->span, describe(b));
}

std::optional<Value> Evaluator::eval_unary(const Expr& e) {
  auto v = eval(*e.operands[0]);
  if (!v) return std::nullopt;
  if (e.text == "!") {
    if (v->kind != Value::Kind::boolean) {
      diags_.emit(Code::wrong_type, e.operands[0]->span, "`!` needs a boolean", describe(*v));
      return std::nullopt;
    }
    return Value::boolean(!v->b);
  }
  if (v->kind == Value::Kind::scalar) return Value::scalar(-v->x, v->dim);
  if (v->kind == Value::Kind::vector) return Value::vector({-v->v[0], -v->v[1], -v->v[2]}, v->dim);
  diags_.emit(Code::wrong_type, e.operands[0]->span, "`-` needs a number or a vector",
              describe(*v));
  return std::nullopt;
}

}  // namespace sinew::frontend
