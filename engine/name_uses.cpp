#include "engine/name_uses.hpp"

#include <map>
#include <memory>
#include <string>
#include <unordered_map>

namespace sinew::engine {
namespace {

using syntax::Expr;
using syntax::ExprKind;
using syntax::Stmt;
using syntax::StmtKind;

bool is_value(NameKind k) {
  return k == NameKind::let || k == NameKind::param || k == NameKind::loop_variable ||
         k == NameKind::parameter || k == NameKind::variant;
}

struct Scope {
  const Scope* parent = nullptr;
  std::unordered_map<std::string, std::vector<const NameDef*>> names;
  void add(const NameDef* d) {
    if (d) names[d->name].push_back(d);
  }
  const std::vector<const NameDef*>* own(const std::string& name) const {
    auto it = names.find(name);
    return it == names.end() ? nullptr : &it->second;
  }
};

class Resolver {
 public:
  explicit Resolver(const std::vector<IndexedTree>& trees) {
    for (const auto& t : trees) {
      for (const NameDef* d : flat(*t.defs))
        defs_[{d->name_span.file.value, d->name_span.begin}] = d;
    }
    for (const auto& t : trees) collect_values(t.tree->stmts, file_);
    for (const auto& t : trees) collect_entities(t.tree->stmts, file_);
  }

  std::vector<NameUse> run(const std::vector<IndexedTree>& trees) {
    for (const auto& t : trees) walk(t.tree->stmts, file_);
    return std::move(uses_);
  }

 private:
  static std::vector<const NameDef*> flat(const std::vector<NameDef>& defs) {
    std::vector<const NameDef*> out;
    for (const auto& d : defs) {
      out.push_back(&d);
      auto inner = flat(d.children);
      out.insert(out.end(), inner.begin(), inner.end());
    }
    return out;
  }

  const NameDef* def(support::Span name_span) const {
    auto it = defs_.find({name_span.file.value, name_span.begin});
    return it == defs_.end() ? nullptr : it->second;
  }

  static support::Span target_span(const Stmt& s) {
    const Expr* e = s.target.get();
    while (e && (e->kind == ExprKind::index || e->kind == ExprKind::member))
      e = e->operands.empty() ? nullptr : e->operands[0].get();
    return e && e->kind == ExprKind::name ? e->span : support::Span{};
  }

  // The names a body gives its own scope: lets, params, variants, cases and submodels.
  void collect_values(const std::vector<Stmt>& body, Scope& scope) {
    for (const auto& s : body) {
      if (s.kind == StmtKind::let || s.kind == StmtKind::param || s.kind == StmtKind::variant ||
          s.kind == StmtKind::case_block || s.kind == StmtKind::submodel)
        scope.add(def(s.name_span));
      if (s.kind == StmtKind::submodel) submodel_scope(s);
    }
  }

  // Nodes, links, surfaces and instances, wherever the loops and branches of `body` put them.
  void collect_entities(const std::vector<Stmt>& body, Scope& scope) {
    for (const auto& s : body) {
      if (s.kind == StmtKind::decl) {
        const NameDef* d = def(target_span(s));
        scope.add(d);
        if (d && d->kind == NameKind::mirror && !s.args.empty() && s.args[0].value)
          mirrored_[d] = {s.args[0].value.get(), &scope};
      } else if (s.kind == StmtKind::for_loop || s.kind == StmtKind::case_block) {
        collect_entities(s.body, scope);
      } else if (s.kind == StmtKind::if_block) {
        collect_entities(s.body, scope);
        collect_entities(s.else_body, scope);
      }
    }
  }

  void submodel_scope(const Stmt& s) {
    const NameDef* d = def(s.name_span);
    if (!d || submodels_.count(d)) return;
    auto scope = std::make_unique<Scope>();
    scope->parent = &file_;
    for (const auto& item : s.items) scope->add(def(item.span));
    collect_values(s.body, *scope);
    collect_entities(s.body, *scope);
    submodels_[d] = std::move(scope);
  }

  static std::vector<const NameDef*> lookup(const Scope* scope, const std::string& name) {
    for (; scope; scope = scope->parent)
      if (const auto* found = scope->own(name)) return *found;
    return {};
  }

  // Where one scope defines both, an operand of arithmetic is the value; elsewhere both stay.
  static std::vector<const NameDef*> pick(std::vector<const NameDef*> defs, bool arithmetic) {
    if (!arithmetic) return defs;
    std::vector<const NameDef*> values;
    for (const NameDef* d : defs)
      if (is_value(d->kind)) values.push_back(d);
    return values.empty() ? defs : values;
  }

  const Scope* submodel_named(const std::string& name) const {
    for (const NameDef* d : lookup(&file_, name)) {
      auto it = submodels_.find(d);
      if (d->kind == NameKind::submodel && it != submodels_.end()) return it->second.get();
    }
    return nullptr;
  }

  // The members of what `e` names (an instance, its mirror, an instance of a loop), if known.
  const Scope* members_of(const Expr& e, const Scope* scope, int depth = 0) const {
    if (depth > 32) return nullptr;  // a mirror of a mirror of ...; a cycle is an error anyway
    const Expr* base = &e;
    while (base->kind == ExprKind::index && !base->operands.empty()) base = base->operands[0].get();
    std::vector<const NameDef*> defs;
    if (base->kind == ExprKind::name) {
      defs = lookup(scope, base->text);
    } else if (base->kind == ExprKind::member && !base->operands.empty()) {
      const Scope* outer = members_of(*base->operands[0], scope, depth + 1);
      if (const auto* found = outer ? outer->own(base->text) : nullptr) defs = *found;
    }
    for (const NameDef* d : defs) {
      if (d->kind == NameKind::instance) {
        if (const Scope* s = submodel_named(d->head)) return s;
      } else if (d->kind == NameKind::mirror) {
        auto it = mirrored_.find(d);
        if (it == mirrored_.end()) continue;
        if (const Scope* s = members_of(*it->second.first, it->second.second, depth + 1)) return s;
      }
    }
    return nullptr;
  }

  void record(support::Span span, const std::vector<const NameDef*>& defs) {
    for (const NameDef* d : defs) uses_.push_back({span, d});
  }

  void expr(const Expr* e, const Scope& scope, bool arithmetic = false) {
    if (!e) return;
    switch (e->kind) {
      case ExprKind::name:
        return record(e->span, pick(lookup(&scope, e->text), arithmetic));
      case ExprKind::member: {
        if (e->operands.empty()) return;
        expr(e->operands[0].get(), scope);
        const Scope* members = members_of(*e->operands[0], &scope);
        const auto* found = members ? members->own(e->text) : nullptr;
        const auto end = e->span.end;
        if (found) record({e->span.file, end - static_cast<uint32_t>(e->text.size()), end}, *found);
        return;
      }
      case ExprKind::index:
        if (e->operands.size() == 2) {
          expr(e->operands[0].get(), scope, arithmetic);
          expr(e->operands[1].get(), scope, true);
        }
        return;
      case ExprKind::unary:
      case ExprKind::binary:
        for (const auto& o : e->operands) expr(o.get(), scope, true);
        return;
      default:
        for (const auto& o : e->operands) expr(o.get(), scope, arithmetic);
    }
  }

  // `J[i] = ...`: the index is a use, the name is the definition.
  void target(const Expr* e, const Scope& scope) {
    for (; e && (e->kind == ExprKind::index || e->kind == ExprKind::member);
         e = e->operands.empty() ? nullptr : e->operands[0].get())
      if (e->kind == ExprKind::index && e->operands.size() == 2)
        expr(e->operands[1].get(), scope, true);
  }

  void decl(const Stmt& s, const Scope& scope) {
    target(s.target.get(), scope);
    const NameDef* d = def(target_span(s));
    const Scope* sub = nullptr;
    if (d && d->kind == NameKind::instance) {
      sub = submodel_named(s.head);
      std::vector<const NameDef*> heads;
      for (const NameDef* h : lookup(&file_, s.head))
        if (h->kind == NameKind::submodel) heads.push_back(h);
      record(s.head_span, heads);
    }
    for (const auto& a : s.args) {
      if (sub && !a.key.empty() && !a.is_flag)
        if (const auto* found = sub->own(a.key)) record(a.key_span, *found);
      expr(a.value.get(), scope);
    }
  }

  void block(const std::vector<Stmt>& body, const Scope& parent, const NameDef* own = nullptr) {
    Scope scope;
    scope.parent = &parent;
    scope.add(own);
    collect_values(body, scope);
    walk(body, scope);
  }

  void walk(const std::vector<Stmt>& body, const Scope& scope) {
    for (const auto& s : body) {
      switch (s.kind) {
        case StmtKind::decl:
          decl(s, scope);
          break;
        case StmtKind::command:
          if (s.head == "import") break;
          for (const auto& a : s.args) expr(a.value.get(), scope);
          break;
        case StmtKind::let:
        case StmtKind::param:
          expr(s.value.get(), scope);
          break;
        case StmtKind::variant:
          break;
        case StmtKind::for_loop:
          expr(s.value.get(), scope, true);
          expr(s.to.get(), scope, true);
          block(s.body, scope, def(s.name_span));
          break;
        case StmtKind::if_block:
          expr(s.value.get(), scope, true);
          block(s.body, scope);
          block(s.else_body, scope);
          break;
        case StmtKind::case_block:
          target(s.target.get(), scope);
          block(s.body, scope);
          break;
        case StmtKind::submodel:
          for (const auto& item : s.items) expr(item.value.get(), scope);
          if (auto it = submodels_.find(def(s.name_span)); it != submodels_.end())
            walk(s.body, *it->second);
          break;
      }
    }
  }

  std::map<std::pair<int32_t, uint32_t>, const NameDef*> defs_;
  Scope file_;
  std::unordered_map<const NameDef*, std::unique_ptr<Scope>> submodels_;
  std::unordered_map<const NameDef*, std::pair<const Expr*, const Scope*>> mirrored_;
  std::vector<NameUse> uses_;
};

}  // namespace

std::vector<NameUse> resolve_uses(const std::vector<IndexedTree>& trees) {
  Resolver r(trees);
  return r.run(trees);
}

}  // namespace sinew::engine
