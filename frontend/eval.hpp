// Constant evaluation of syntax expressions with units, in lexical scopes.
#pragma once
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "frontend/value.hpp"
#include "grammar/syntax.hpp"
#include "support/diagnostics.hpp"

namespace sinew::frontend {

struct Binding {
  Value value;
  support::Span defined_at;
  bool is_param = false;
  bool is_variant = false;
  size_t index = 0;  ///< into ir::Model::params / variants when is_param / is_variant
  bool used = false;
  bool failed = false;  ///< its definition had an error (already reported): uses stay silent
};

/// Nested scopes of values (let, param, loop variables, submodel parameters).
class Scopes {
 public:
  Scopes() { push(); }
  /// Frames are kept when popped (cleared), so a loop's scope costs no allocation per iteration.
  void push() {
    if (depth_ == frames_.size()) frames_.emplace_back();
    ++depth_;
  }
  void pop();
  /// 1 at the top level of the model (scopes pushed by loops, conditions and instances above).
  size_t depth() const { return depth_; }
  /// Innermost binding of `name`, or nullptr.
  Binding* find(const std::string& name);
  /// Binds in the innermost scope; returns the binding that `name` already had (anywhere).
  Binding* bind(const std::string& name, Binding b);
  std::vector<std::string> visible_names() const;
  /// Parameters and variables of the outer scopes are hidden inside a submodel body.
  void set_barrier() { barriers_.push_back(depth_ - 1); }
  void clear_barrier() { barriers_.pop_back(); }

 private:
  std::vector<std::unordered_map<std::string, Binding>> frames_;  ///< [0, depth_) are live
  size_t depth_ = 0;
  std::vector<size_t> barriers_;
  size_t lowest_visible() const;
};

/// What a built-in word is ("constant" for `pi`, "literal", "function", "law", "unit"), or
/// nullptr: such a word may not name a value (eval_funcs.cpp).
const char* builtin_kind(std::string_view name);

class Evaluator {
 public:
  Evaluator(support::DiagnosticEngine& diags, Scopes& scopes) : diags_(diags), scopes_(scopes) {}

  /// Names defined somewhere in the file (for "used before its definition").
  void set_later_names(const std::unordered_map<std::string, support::Span>* later) {
    later_ = later;
  }
  /// Names whose definitions were lost to an error already reported: their uses stay silent.
  void set_broken_names(const std::unordered_set<std::string>* broken) { broken_ = broken; }
  /// Where to mark params and variants as used (for lint W1012).
  void set_usage(std::vector<ir::Param>* params, std::vector<ir::Variant>* variants) {
    params_ = params;
    variants_ = variants;
  }
  /// Evaluates `e`; reports and returns nullopt on any error.
  std::optional<Value> eval(const syntax::Expr& e);
  /// A scalar of dimension `want`; a dimensionless value is read in `bare_unit` (the legacy
  /// unit of the slot, e.g. "mm" or "Pa"). Reports a mismatch at `e`.
  std::optional<double> scalar(const syntax::Expr& e, Dim want, std::string_view bare_unit,
                               std::string_view what);
  std::optional<ir::Vec3> vector(const syntax::Expr& e, Dim want, std::string_view bare_unit,
                                 std::string_view what);
  std::optional<long long> integer(const syntax::Expr& e, std::string_view what);
  std::optional<bool> boolean(const syntax::Expr& e, std::string_view what);
  std::optional<Value> eval_law_public(const syntax::Expr& e, bool* known) {
    return eval_law(e, known);
  }
  /// Parses a number literal (reports E0204 for 1e999 and the like).
  std::optional<double> literal(const syntax::Expr& e);

 private:
  std::optional<Value> eval_name(const syntax::Expr& e);
  std::optional<Value> eval_unary(const syntax::Expr& e);
  std::optional<Value> eval_binary(const syntax::Expr& e);
  bool known_choice(const syntax::Expr& e, const Value& a, const Value& b);
  std::optional<Value> eval_call(const syntax::Expr& e);
  /// `toe_linear(0.02, 0.874)`, `hill(...)`, ...: nullopt with `*known` false for other names.
  std::optional<Value> eval_law(const syntax::Expr& e, bool* known);
  std::optional<Value> eval_tuple(const syntax::Expr& e);
  std::optional<Value> apply_unit(const syntax::Expr& e, Value v);
  std::optional<Value> finite(const syntax::Expr& e, Value v);
  void mismatch(const syntax::Expr& e, const std::string& message, const Value& a, const Value& b);

  support::DiagnosticEngine& diags_;
  Scopes& scopes_;
  const std::unordered_map<std::string, support::Span>* later_ = nullptr;
  const std::unordered_set<std::string>* broken_ = nullptr;
  std::vector<ir::Param>* params_ = nullptr;
  std::vector<ir::Variant>* variants_ = nullptr;
};

}  // namespace sinew::frontend
