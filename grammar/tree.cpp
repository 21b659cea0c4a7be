// Parse tree -> syntax tree. The parse tree's shape is fixed by rules.hpp and selector<>;
// each function below handles one rule's node.
#include "grammar/internal/tree.hpp"

#include <algorithm>
#include <vector>

namespace sinew::grammar {

using syntax::Expr;
using syntax::ExprKind;
using syntax::ExprPtr;

namespace {
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kRecycleNodes = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kRecycleNodes = false;
#else
constexpr bool kRecycleNodes = true;
#endif
#else
constexpr bool kRecycleNodes = true;
#endif

/// Freed node blocks of this thread, returned to the heap when the thread ends.
struct NodePool {
  static constexpr size_t kMaxKept = 1 << 14;
  std::vector<void*> free;
  NodePool(const NodePool&) = delete;
  NodePool& operator=(const NodePool&) = delete;
  NodePool() { free.reserve(kMaxKept); }  // so push_back in delete never allocates
  ~NodePool() {
    for (void* p : free) ::operator delete(p);
  }
};
NodePool& node_pool() {
  thread_local NodePool pool;
  return pool;
}
}  // namespace

void* Node::operator new(std::size_t size) {
  if (kRecycleNodes && size == sizeof(Node)) {
    NodePool& pool = node_pool();
    if (!pool.free.empty()) {
      void* p = pool.free.back();
      pool.free.pop_back();
      return p;
    }
  }
  return ::operator new(size);
}

void Node::operator delete(void* p, std::size_t size) noexcept {
  if (kRecycleNodes && size == sizeof(Node)) {
    NodePool& pool = node_pool();
    if (pool.free.size() < NodePool::kMaxKept) {
      pool.free.push_back(p);
      return;
    }
  }
  ::operator delete(p);
}

FailureTracker*& current_tracker() {
  thread_local FailureTracker* tracker = nullptr;
  return tracker;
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

support::Span TreeConverter::span(const Node& n) const {
  return support::Span{file_, static_cast<uint32_t>(n.m_begin.data - base_),
                       static_cast<uint32_t>(n.m_end.data - base_)};
}

namespace {
ExprPtr make(ExprKind kind, support::Span span, std::string text = {}) {
  auto e = std::make_unique<Expr>();
  e->kind = kind;
  e->span = span;
  e->text = std::move(text);
  return e;
}
}  // namespace

ExprPtr TreeConverter::name_ref(const Node& n) const {
  ExprPtr e = make(ExprKind::name, span(*n.children[0]), n.children[0]->string());
  for (size_t i = 1; i < n.children.size(); ++i) {
    const Node& suffix = *n.children[i];
    support::Span whole{file_, e->span.begin, span(suffix).end};
    if (suffix.is_type<rules::index_suffix>()) {
      ExprPtr idx = make(ExprKind::index, whole);
      idx->operands.push_back(std::move(e));
      idx->operands.push_back(expr(*suffix.children[0]));
      e = std::move(idx);
    } else {
      ExprPtr mem = make(ExprKind::member, whole, suffix.children[0]->string());
      mem->operands.push_back(std::move(e));
      e = std::move(mem);
    }
  }
  return e;
}

ExprPtr TreeConverter::primary(const Node& n) const {
  if (n.is_type<rules::num_lit>()) {
    ExprPtr e = make(ExprKind::number, span(n), n.children[0]->string());
    if (n.children.size() > 1) {
      e->unit = n.children[1]->string();
      e->unit_span = span(*n.children[1]);
    }
    return e;
  }
  if (n.is_type<rules::string_lit>()) {
    std::string_view s = n.string_view();
    return make(ExprKind::string, span(n), std::string(s.substr(1, s.size() - 2)));
  }
  if (n.is_type<rules::bool_lit>()) return make(ExprKind::boolean, span(n), n.string());
  if (n.is_type<rules::name_ref>()) return name_ref(n);
  if (n.is_type<rules::call>()) {
    ExprPtr e = make(ExprKind::call, span(n), n.children[0]->string());
    for (size_t i = 1; i < n.children.size(); ++i) e->operands.push_back(expr(*n.children[i]));
    return e;
  }
  // paren: expressions, then an optional unit.
  ExprPtr e = make(ExprKind::paren, span(n));
  for (const auto& c : n.children) {
    if (c->is_type<rules::unit>()) {
      e->unit = c->string();
      e->unit_span = span(*c);
    } else {
      e->operands.push_back(expr(*c));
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

ExprPtr TreeConverter::fold_binary(const Node& n) const {
  ExprPtr lhs = expr(*n.children[0]);
  for (size_t i = 1; i + 1 < n.children.size(); i += 2) {
    ExprPtr rhs = expr(*n.children[i + 1]);
    ExprPtr bin = make(ExprKind::binary, support::Span{file_, lhs->span.begin, rhs->span.end},
                       n.children[i]->string());
    bin->operands.push_back(std::move(lhs));
    bin->operands.push_back(std::move(rhs));
    lhs = std::move(bin);
  }
  return lhs;
}

ExprPtr TreeConverter::expr(const Node& n) const {
  if (n.is_type<rules::unary>()) {
    if (n.children.size() == 1) return expr(*n.children[0]);
    ExprPtr e = make(ExprKind::unary, span(n), n.children[0]->string());
    e->operands.push_back(expr(*n.children[1]));
    return e;
  }
  if (n.is_type<rules::power>() || n.is_type<rules::mul_expr>() || n.is_type<rules::add_expr>() ||
      n.is_type<rules::cmp_expr>() || n.is_type<rules::and_expr>() || n.is_type<rules::expr>()) {
    return fold_binary(n);
  }
  return primary(n);
}

syntax::Arg TreeConverter::argument(const Node& n) const {
  syntax::Arg a;
  a.span = span(n);
  if (n.is_type<rules::flag>()) {
    a.is_flag = true;
    a.key = n.children[0]->string();
    a.key_span = span(*n.children[0]);
  } else if (n.is_type<rules::keyword_arg>()) {
    a.key = n.children[0]->string();
    a.key_span = span(*n.children[0]);
    a.value = expr(*n.children[1]);
  } else {
    a.value = expr(n);
  }
  return a;
}

void TreeConverter::fill_args(const Node& n, size_t first, syntax::Stmt& s) const {
  for (size_t i = first; i < n.children.size(); ++i) s.args.push_back(argument(*n.children[i]));
}

namespace {
void set_name(syntax::Stmt& s, const Node& n, const TreeConverter& c) {
  s.name = n.string();
  s.name_span = c.span(n);
}
}  // namespace

syntax::Stmt TreeConverter::stmt(const Node& n) const {
  using syntax::StmtKind;
  syntax::Stmt s;
  s.span = span(n);
  const auto& ch = n.children;
  if (n.is_type<rules::decl>()) {
    s.kind = StmtKind::decl;
    s.target = name_ref(*ch[0]);
    s.head = ch[1]->string();
    s.head_span = span(*ch[1]);
    fill_args(n, 2, s);
  } else if (n.is_type<rules::command>()) {
    s.kind = StmtKind::command;
    s.head = ch[0]->string();
    s.head_span = span(*ch[0]);
    fill_args(n, 1, s);
  } else if (n.is_type<rules::let_stmt>() || n.is_type<rules::param_stmt>()) {
    s.kind = n.is_type<rules::let_stmt>() ? StmtKind::let : StmtKind::param;
    set_name(s, *ch[0], *this);
    s.value = expr(*ch[1]);
  } else if (n.is_type<rules::variant_stmt>()) {
    s.kind = StmtKind::variant;
    set_name(s, *ch[0], *this);
    for (size_t i = 1; i < ch.size(); ++i) {
      s.choices.push_back(ch[i]->string());
      s.choice_spans.push_back(span(*ch[i]));
    }
  } else if (n.is_type<rules::for_head>()) {
    s.kind = StmtKind::for_loop;
    set_name(s, *ch[0], *this);
    s.value = expr(*ch[1]);
    s.to = expr(*ch[2]);
  } else if (n.is_type<rules::if_head>()) {
    s.kind = StmtKind::if_block;
    s.value = expr(*ch[0]);
  } else if (n.is_type<rules::case_head>()) {
    s.kind = StmtKind::case_block;
    set_name(s, *ch[0], *this);
  } else if (n.is_type<rules::submodel_head>()) {
    s.kind = StmtKind::submodel;
    set_name(s, *ch[0], *this);
    for (size_t i = 1; i < ch.size(); ++i) {
      syntax::SubItem item;
      item.span = span(*ch[i]);
      if (ch[i]->is_type<rules::sub_param>()) {
        item.name = ch[i]->children[0]->string();
        item.value = expr(*ch[i]->children[1]);
      } else {
        item.name = ch[i]->string();
      }
      s.items.push_back(std::move(item));
    }
  }
  return s;
}

}  // namespace sinew::grammar
