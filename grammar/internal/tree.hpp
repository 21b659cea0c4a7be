// PRIVATE to grammar/: the flat parse tree that a PEGTL control builds while the grammar runs,
// the failure tracker that produces "expected ..." messages, and the conversion of the flat
// tree into syntax:: types.
//
// The tree is one vector of nodes in pre-order, reused for every unit of a file: a kept rule
// pushes its node when it starts and either closes it (end offset, subtree size) when it
// succeeds or truncates the vector back when it fails; a rule that is not kept truncates back
// when it fails too, so nodes of a failed attempt never survive. No heap allocation per node.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <tao/pegtl.hpp>
#include <type_traits>
#include <vector>

#include "grammar/internal/rules.hpp"
#include "grammar/syntax.hpp"

namespace sinew::grammar {

template <class... Rules>
struct rule_list {};

// Rules kept as tree nodes; everything else is folded away (its kept sub-rules become
// children of the nearest kept ancestor).
using kept_rules =
    rule_list<rules::num_lit, rules::number, rules::unit, rules::string_lit, rules::bool_lit,
              rules::paren, rules::call, rules::name_ref, rules::ident, rules::index_suffix,
              rules::member_suffix, rules::op_pow, rules::op_mul, rules::op_add, rules::op_cmp,
              rules::op_and, rules::op_or, rules::op_neg, rules::power, rules::unary,
              rules::mul_expr, rules::add_expr, rules::cmp_expr, rules::and_expr, rules::expr,
              rules::arg_key, rules::keyword_arg, rules::flag, rules::stmt_name, rules::kind_word,
              rules::decl, rules::command_word, rules::command, rules::let_stmt, rules::param_stmt,
              rules::choice, rules::variant_stmt, rules::for_head, rules::if_head, rules::else_head,
              rules::block_close, rules::case_head, rules::port, rules::sub_param,
              rules::submodel_head>;

template <class Rule, class... Rules>
constexpr int index_in(rule_list<Rules...> /*unused*/) {
  int index = 0;
  int found = -1;
  ((std::is_same_v<Rule, Rules> ? (found = index, ++index) : ++index), ...);
  return found;
}
/// The node type of a kept rule; -1 for rules that are not kept.
template <class Rule>
inline constexpr int kRuleId = index_in<Rule>(kept_rules{});

/// Whether a kept node can be created while `Rule` runs (conservatively true past `Depth`
/// levels of sub-rules): rules that cannot skip the builder's bookkeeping.
template <class Rule, int Depth>
constexpr bool may_hold_kept();
template <class List, int Depth>
struct any_may_hold_kept;
template <class... Rules, int Depth>
struct any_may_hold_kept<tao::pegtl::type_list<Rules...>, Depth> {
  static constexpr bool value = (may_hold_kept<Rules, Depth>() || ...);
};
template <class Rule, int Depth>
constexpr bool may_hold_kept() {
  if constexpr (kRuleId<Rule> >= 0 || Depth == 0) {
    return true;
  } else {
    return any_may_hold_kept<typename Rule::subs_t, Depth - 1>::value;
  }
}

/// The furthest position where a named rule failed, and what was expected there.
struct FailureTracker {
  const char* furthest = nullptr;
  std::vector<std::string_view> expected;
  void clear() {
    furthest = nullptr;
    expected.clear();
  }
  void record(const char* at, std::string_view what);
};

struct FlatNode {
  int32_t rule = -1;
  uint32_t begin = 0, end = 0;  ///< byte offsets into the file text
  uint32_t size = 1;            ///< nodes in this subtree, this one included
};

/// The tree of one unit, and the builder state the control below writes into.
struct FlatTree {
  const char* base = nullptr;  ///< the file text: offsets count from here
  std::vector<FlatNode> nodes;
  FailureTracker* tracker = nullptr;
  void reset(const char* text) {
    base = text;
    nodes.clear();
    depth_ = 0;
  }
  uint32_t offset(const char* at) const { return static_cast<uint32_t>(at - base); }
  /// Remembers the node count when a rule starts; returns it when the rule ends.
  void open() {
    if (depth_ == open_.size()) open_.resize(open_.empty() ? 256 : 2 * open_.size());
    open_[depth_++] = static_cast<uint32_t>(nodes.size());
  }
  uint32_t close() { return open_[--depth_]; }

 private:
  std::vector<uint32_t> open_;  ///< node count when each active rule started
  size_t depth_ = 0;
};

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

/// The PEGTL control: builds the FlatTree and records named failures.
template <class Rule>
struct flat_control : tao::pegtl::normal<Rule> {
  static constexpr int kId = kRuleId<Rule>;
  static constexpr bool kTracked = may_hold_kept<Rule, 6>();

  template <class Input>
  static void start(const Input& in, FlatTree& t) {
    if constexpr (kTracked) t.open();
    if constexpr (kId >= 0) t.nodes.push_back(FlatNode{kId, t.offset(in.current()), 0, 1});
  }
  template <class Input>
  static void success(const Input& in, FlatTree& t) {
    if constexpr (kTracked) {
      const uint32_t first = t.close();
      if constexpr (kId >= 0) {
        FlatNode& n = t.nodes[first];
        n.end = t.offset(in.current());
        n.size = static_cast<uint32_t>(t.nodes.size()) - first;
      }
    }
  }
  template <class Input>
  static void failure(const Input& in, FlatTree& t) {
    if constexpr (kTracked) t.nodes.resize(t.close());
    if constexpr (expected_name<Rule>::value != nullptr) {
      if (t.tracker) t.tracker->record(in.current(), expected_name<Rule>::value);
    }
  }
};

class NodeRef;
/// Sibling nodes [first, last) of a FlatTree, iterated in order.
struct NodeRange {
  struct Iter {
    const FlatTree* t;
    uint32_t i;
    NodeRef operator*() const;
    Iter& operator++() {
      i += t->nodes[i].size;
      return *this;
    }
    bool operator!=(const Iter& o) const { return i != o.i; }
  };
  Iter first, last;
  Iter begin() const { return first; }
  Iter end() const { return last; }
};

/// A node of a FlatTree, with the accessors the converter needs.
class NodeRef {
 public:
  NodeRef(const FlatTree& t, uint32_t index) : t_(&t), i_(index) {}
  template <class Rule>
  bool is() const {
    return node().rule == kRuleId<Rule>;
  }
  NodeRange children() const { return {{t_, i_ + 1}, {t_, i_ + node().size}}; }
  size_t child_count() const;
  NodeRef child(size_t k) const;  ///< the k-th child (k < child_count())
  bool has_children() const { return node().size > 1; }
  std::string_view view() const {
    return {t_->base + node().begin, static_cast<size_t>(node().end - node().begin)};
  }
  std::string str() const { return std::string(view()); }
  uint32_t begin() const { return node().begin; }
  uint32_t end() const { return node().end; }

 private:
  const FlatNode& node() const { return t_->nodes[i_]; }
  const FlatTree* t_;
  uint32_t i_;
};

inline NodeRef NodeRange::Iter::operator*() const { return NodeRef(*t, i); }

/// The top-level nodes of a unit (the tree has no root node).
inline NodeRange top_level(const FlatTree& t) {
  return {{&t, 0}, {&t, static_cast<uint32_t>(t.nodes.size())}};
}

/// The fast path (plain_line.cpp): when the unit at `pos` is a plain netlist declaration, adds
/// the nodes the grammar would build for it to `t`, sets *unit_end and returns true; otherwise
/// leaves `t` empty and returns false, and the grammar decides.
bool scan_plain_decl(std::string_view text, size_t pos, FlatTree& t, size_t* unit_end);

/// Converts flat-tree nodes of one file into syntax:: types.
class TreeConverter {
 public:
  explicit TreeConverter(support::FileId file) : file_(file) {}
  syntax::ExprPtr expr(NodeRef n) const;
  /// A simple statement or block header node -> Stmt (blocks have an empty body).
  syntax::Stmt stmt(NodeRef n) const {
    syntax::Stmt s;
    stmt(n, s);
    return s;
  }
  /// The same, into a default-constructed `s`.
  void stmt(NodeRef n, syntax::Stmt& s) const;
  support::Span span(NodeRef n) const { return support::Span{file_, n.begin(), n.end()}; }

 private:
  syntax::ExprPtr fold_binary(NodeRef n) const;
  syntax::ExprPtr primary(NodeRef n) const;
  syntax::ExprPtr name_ref(NodeRef n) const;
  syntax::Arg argument(NodeRef n) const;
  void fill_args(NodeRef n, size_t first, syntax::Stmt& s) const;
  void sub_items(NodeRef n, syntax::Stmt& s) const;

  support::FileId file_;
};

}  // namespace sinew::grammar
