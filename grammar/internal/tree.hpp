// PRIVATE to grammar/: the PEGTL parse-tree selector, the failure tracker that produces
// "expected ..." messages, and the conversion of a parse tree into syntax:: types.
#pragma once
#include <string_view>
#include <tao/pegtl/contrib/parse_tree.hpp>
#include <vector>

#include "grammar/internal/rules.hpp"
#include "grammar/syntax.hpp"

namespace sinew::grammar {

namespace pt = tao::pegtl::parse_tree;

/// A parse-tree node whose storage is recycled: PEGTL allocates a node when a kept rule
/// starts and frees it when the rule fails, which made malloc/free most of the parse time.
/// Each thread keeps its own free list (bounded); sanitizer builds use plain new/delete so
/// that use-after-free in tree code stays visible.
struct Node : pt::basic_node<Node> {
  static void* operator new(std::size_t size);
  static void operator delete(void* p, std::size_t size) noexcept;
};

// Rules kept as parse-tree nodes; everything else is folded away.
template <class Rule>
using selector = pt::selector<
    Rule,
    pt::store_content::on<
        rules::num_lit, rules::number, rules::unit, rules::string_lit, rules::bool_lit,
        rules::paren, rules::call, rules::name_ref, rules::ident, rules::index_suffix,
        rules::member_suffix, rules::op_pow, rules::op_mul, rules::op_add, rules::op_cmp,
        rules::op_and, rules::op_or, rules::op_neg, rules::power, rules::unary, rules::mul_expr,
        rules::add_expr, rules::cmp_expr, rules::and_expr, rules::expr, rules::arg_key,
        rules::keyword_arg, rules::flag, rules::stmt_name, rules::kind_word, rules::decl,
        rules::command_word, rules::command, rules::let_stmt, rules::param_stmt, rules::choice,
        rules::variant_stmt, rules::for_head, rules::if_head, rules::else_head, rules::block_close,
        rules::case_head, rules::port, rules::sub_param, rules::submodel_head>>;

/// The furthest position where a named rule failed, and what was expected there.
struct FailureTracker {
  const char* furthest = nullptr;
  std::vector<std::string_view> expected;
  void record(const char* at, std::string_view what);
};
FailureTracker*& current_tracker();

/// What to call a rule in "expected ..." messages; nullptr for rules not worth naming.
template <class Rule>
struct expected_name {
  static constexpr const char* value = nullptr;
};
#define SINEW_EXPECTED(rule, text)             \
  template <>                                  \
  struct expected_name<rule> {                 \
    static constexpr const char* value = text; \
  };
SINEW_EXPECTED(rules::number, "a number")
SINEW_EXPECTED(rules::ident, "a name")
SINEW_EXPECTED(rules::stmt_name, "a name")
SINEW_EXPECTED(rules::kind_word, "a kind (JOINT, BONE, TENDON, ...)")
SINEW_EXPECTED(rules::unit, "a unit")
SINEW_EXPECTED(rules::string_lit, "a string")
SINEW_EXPECTED(rules::terminator, "end of line")
SINEW_EXPECTED(rules::block_open, "`{`")
SINEW_EXPECTED(rules::kw_in, "`in`")
SINEW_EXPECTED(rules::op_add, "an operator")
SINEW_EXPECTED(rules::op_mul, "an operator")
SINEW_EXPECTED(tao::pegtl::one<'='>, "`=`")
SINEW_EXPECTED(tao::pegtl::one<')'>, "`)`")
SINEW_EXPECTED(tao::pegtl::one<']'>, "`]`")
SINEW_EXPECTED(tao::pegtl::one<'('>, "`(`")
#undef SINEW_EXPECTED

template <class Rule>
struct tracking_control : tao::pegtl::normal<Rule> {
  template <class Input, class... States>
  static void failure(const Input& in, States&&... /*unused*/) {
    if constexpr (expected_name<Rule>::value != nullptr) {
      if (FailureTracker* t = current_tracker())
        t->record(in.current(), expected_name<Rule>::value);
    }
  }
};

/// Converts parse-tree nodes of one file (whose text starts at `base`) into syntax:: types.
class TreeConverter {
 public:
  TreeConverter(support::FileId file, const char* base) : file_(file), base_(base) {}
  syntax::ExprPtr expr(const Node& n) const;
  /// A simple statement or block header node -> Stmt (blocks have an empty body).
  syntax::Stmt stmt(const Node& n) const;
  support::Span span(const Node& n) const;

 private:
  syntax::ExprPtr fold_binary(const Node& n) const;
  syntax::ExprPtr primary(const Node& n) const;
  syntax::ExprPtr name_ref(const Node& n) const;
  syntax::Arg argument(const Node& n) const;
  void fill_args(const Node& n, size_t first, syntax::Stmt& s) const;

  support::FileId file_;
  const char* base_;
};

}  // namespace sinew::grammar
