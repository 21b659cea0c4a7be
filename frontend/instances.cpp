// Submodels: definitions, instances (ports bound to nodes, typed defaulted parameters,
// recursion caught with its cycle).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "frontend/lower.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Stmt;

void Lowerer::submodel_def(const Stmt& s) {
  if (current_case_ >= 0 || !prefix_.empty()) {
    diags_.emit(Code::misplaced_statement, s.span,
                "a submodel is defined at the top level of a file", "not allowed here");
    return;
  }
  auto [it, inserted] = submodels_.emplace(s.name, &s);
  if (!inserted) {
    diags_
        .emit(Code::duplicate_name, s.name_span, "submodel `" + s.name + "` is defined twice",
              "defined again here")
        .label(it->second->name_span, "first defined here");
    return;
  }
  for (size_t i = 0; i < s.items.size(); ++i) {
    for (size_t k = 0; k < i; ++k) {
      if (s.items[k].name != s.items[i].name) continue;
      diags_
          .emit(Code::duplicate_name, s.items[i].span, "`" + s.items[i].name + "` is listed twice",
                "again here")
          .label(s.items[k].span, "first listed here");
    }
  }
  for (const auto& item : s.items)
    if (item.value) check_value_name(item.name, item.span, false);  // a parameter
  submodel_index_[s.name] = model_.submodels.size();
  model_.submodels.push_back(ir::Submodel{s.name, provenance(s.span), false});
}

namespace {
/// Instances inside instances, at most this deep.
constexpr size_t kMaxInstanceDepth = 64;
}  // namespace

void Lowerer::instance(const Stmt& s, const NameRef& name) {
  const Stmt& def = *submodels_.at(s.head);
  model_.submodels[submodel_index_.at(s.head)].used = true;
  auto on_stack = std::find(instantiating_.begin(), instantiating_.end(), s.head);
  if (on_stack != instantiating_.end()) {
    std::string cycle;
    for (auto it = on_stack; it != instantiating_.end(); ++it) cycle += "`" + *it + "` -> ";
    cycle += "`" + s.head + "`";
    diags_
        .emit(Code::recursive_submodel, s.head_span,
              "submodel `" + s.head + "` instantiates itself", "recursive instance")
        .note("the cycle is " + cycle)
        .label(def.name_span, "`" + s.head + "` is defined here");
    return;
  }
  if (instantiating_.size() >= kMaxInstanceDepth) {
    // Elaboration recurses once per level: a deeper chain could exhaust the stack. The
    // context notes of the diagnostic name every instance of the chain.
    diags_
        .emit(
            Code::expansion_limit, s.head_span,
            "instances are nested more than " + std::to_string(kMaxInstanceDepth) + " levels deep",
            "one level too many")
        .note("a submodel's body may instantiate submodels, at most " +
              std::to_string(kMaxInstanceDepth) + " levels down from the model");
    limit_hit_ = true;  // a tree of such chains would report it at every leaf
    return;
  }
  std::vector<const syntax::SubItem*> ports, params;
  for (const auto& item : def.items) (item.value ? params : ports).push_back(&item);
  auto pos = positional(s);
  bool ok = true;
  if (pos.size() > ports.size()) {
    diags_
        .emit(Code::wrong_argument_count, pos[ports.size()]->span,
              "`" + s.head + "` has " + std::to_string(ports.size()) + " ports, " +
                  std::to_string(pos.size()) + " nodes were given",
              "extra argument")
        .label(def.name_span, "defined here");
    ok = false;
  }
  std::unordered_map<std::string, NameRef> bound;
  for (size_t i = 0; i < ports.size(); ++i) {
    const syntax::Arg* kw = keyword(s, ports[i]->name);
    const syntax::Expr* e = i < pos.size() ? pos[i]->value.get() : kw ? kw->value.get() : nullptr;
    if (i < pos.size() && kw) {  // the positional one used to win silently
      diags_
          .emit(Code::duplicate_name, kw->key_span,
                "port `" + ports[i]->name + "` of `" + s.head + "` is bound twice",
                "bound again by name")
          .note("already bound by position here", pos[i]->span)
          .help("bind each port once: by position or `" + ports[i]->name + "=`");
      ok = false;
    }
    if (!e) {
      diags_
          .emit(Code::missing_port, s.span,
                "instance `" + name.key + "` does not bind port `" + ports[i]->name + "` of `" +
                    s.head + "`",
                "missing port `" + ports[i]->name + "`")
          .label(ports[i]->span, "port declared here");
      ok = false;
      continue;
    }
    if (auto ref = node_ref(*e, "a port")) {
      bound.emplace(ports[i]->name, *ref);
    } else {
      ok = false;
    }
  }
  // Arguments are evaluated in the caller's scope, before the body's scope opens.
  std::unordered_map<std::string, std::pair<Value, const syntax::Arg*>> given;
  for (const auto& a : s.args) {
    if (a.is_flag) {
      diags_.emit(Code::unknown_flag, a.span, "an instance takes no flags", "not allowed");
      ok = false;
      continue;
    }
    if (a.key.empty() || bound.count(a.key)) continue;
    auto p =
        std::find_if(params.begin(), params.end(), [&](auto* it) { return it->name == a.key; });
    if (p == params.end()) {
      std::vector<std::string> names;
      for (const auto& it : def.items) names.push_back(it.name);
      auto b = diags_.emit(Code::unknown_argument, a.key_span,
                           "`" + s.head + "` has no parameter or port `" + a.key + "`", "unknown");
      if (auto close = support::closest_name(a.key, names))
        b.fix_if(a.key_span, a.key, *close, "did you mean `" + *close + "`?");
      if (!names.empty())
        b.note("`" + s.head + "` takes " + fmt::format("`{}`", fmt::join(names, "`, `")));
      ok = false;
      continue;
    }
    if (auto v = eval_.eval(*a.value)) {
      given.emplace(a.key, std::make_pair(*v, &a));
    } else {
      ok = false;
    }
  }
  if (!ok) {
    broken_names_.insert(name.key);  // what the instance would define is not reported as unknown
    return;
  }
  push_context(
      {support::Severity::note, "in instance `" + name.key + "` of `" + s.head + "`", s.span});
  std::string saved_prefix = prefix_;
  prefix_ = name.key + ".";
  port_frames_.push_back(std::move(bound));
  instantiating_.push_back(s.head);
  scopes_.push();
  scopes_.set_barrier();
  bool typed = true;
  for (const auto* p : params) {
    auto def_value = eval_.eval(*p->value);
    if (!def_value) continue;
    Binding b;
    b.value = *def_value;
    b.defined_at = p->span;
    b.used = true;
    auto it = given.find(p->name);
    if (it != given.end()) {
      const Value& v = it->second.first;
      if (v.kind != def_value->kind || v.dim != def_value->dim) {
        diags_
            .emit(Code::wrong_parameter_type, it->second.second->value->span,
                  "parameter `" + p->name + "` of `" + s.head + "` is " + describe(*def_value) +
                      ", not " + describe(v),
                  describe(v))
            .label(p->span, "declared here");
        typed = false;
        continue;
      }
      b.value = v;
    }
    scopes_.bind(p->name, b);
  }
  if (typed) {
    stmts(def.body);
  } else {  // the body would only repeat the argument's error, inside the submodel
    broken_names_.insert(name.key);
  }
  scopes_.clear_barrier();
  scopes_.pop();
  instantiating_.pop_back();
  port_frames_.pop_back();
  prefix_ = saved_prefix;
  pop_context();
}

}  // namespace sinew::frontend
