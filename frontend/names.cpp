// Names of nodes, elements and surfaces: building `J[3]` / `radial.A` keys, definitions with
// duplicate checks, deferred references, argument-list checks, provenance and context frames.
#include <algorithm>
#include <cctype>
#include <cmath>

#include "frontend/lower.hpp"
#include "frontend/units.hpp"
#include "ir/heap.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Expr;
using syntax::ExprKind;

std::optional<NameRef> Lowerer::name_of(const Expr& e) {
  switch (e.kind) {
    case ExprKind::name:
      return NameRef{prefix_ + e.text, e.span};
    case ExprKind::index: {
      auto base = name_of(*e.operands[0]);
      auto i = eval_.integer(*e.operands[1], "an index");
      if (!base || !i) return std::nullopt;
      return NameRef{base->key + "[" + std::to_string(*i) + "]", e.span};
    }
    case ExprKind::member: {
      auto base = name_of(*e.operands[0]);
      if (!base) return std::nullopt;
      return NameRef{base->key + "." + e.text, e.span};
    }
    default:
      diags_.emit(Code::wrong_type, e.span, "expected a name", "not a name");
      return std::nullopt;
  }
}

std::optional<NameRef> Lowerer::node_ref(const Expr& e, std::string_view what) {
  if (e.kind != ExprKind::name && e.kind != ExprKind::index && e.kind != ExprKind::member) {
    diags_.emit(Code::wrong_type, e.span, std::string(what) + " must be a name", "not a name");
    return std::nullopt;
  }
  // A port of the submodel being instantiated stands for the node it is bound to.
  if (e.kind == ExprKind::name) {
    if (const NameRef* bound = port_binding(e.text)) return NameRef{bound->key, e.span};
  }
  return name_of(e);
}

namespace {
bool plain_identifier(std::string_view s) {
  return !s.empty() && s.find_first_of("[.") == std::string_view::npos;
}
}  // namespace

// `let pi = 3` made `(7 * pi)` 21 and `let mm = 5 cm` made `(4 * mm)` 200 mm while `(4 mm)`
// stayed 4 mm; `let C = 3 mm` beside a joint `C` made `TENDON P C C ..` a rest length of 3 mm.
bool Lowerer::check_value_name(const std::string& name, support::Span at, bool entities) {
  if (const char* kind = builtin_kind(name)) {
    diags_.emit(Code::redefinition, at, "`" + name + "` cannot be redefined", "defined again here")
        .note("`" + name + "` is a built-in " + kind)
        .help("choose another name");
    return false;
  }
  if (!entities) return true;
  const std::string key = prefix_ + name;
  const std::pair<const NameSpace*, const char*> spaces[] = {
      {&nodes_, "joint"}, {&elements_, "link"}, {&surfaces_, "surface"}};
  for (const auto& [ns, kind] : spaces) {
    auto it = ns->find(key);
    if (it == ns->end()) continue;
    diags_
        .emit(Code::redefinition, at,
              "`" + name + "` is already the name of a " + kind + " in this scope",
              "value defined here")
        .label(it->second.span, std::string(kind) + " `" + name + "` defined here")
        .help("choose another name: the value would be read where the " + std::string(kind) +
              " is meant");
    return false;
  }
  return true;
}

// A param is overridden and a variant chosen by its name: one statement must make one of each,
// so both belong at the top level of a file (not in a loop, a branch, a case or a submodel).
bool Lowerer::check_top_level(const syntax::Stmt& s, const char* what) {
  if (prefix_.empty() && scopes_.depth() == 1 && current_case_ < 0) return true;
  diags_
      .emit(Code::misplaced_statement, s.span,
            std::string("a ") + what + " is declared at the top level of a file",
            "not allowed here")
      .note(std::string("`--") + (std::string(what) == "param" ? "set" : "variant") +
            " NAME=...` must name one " + what +
            ": in a loop, a branch or a submodel it would make one per pass")
      .help("declare it at the top level and use it here");
  return false;
}

bool Lowerer::define(std::unordered_map<std::string, Defined>& ns, const NameRef& name, int32_t id,
                     std::string_view what) {
  // A joint, link or surface named like a value visible here (`let C = 3 mm`, then `C = JOINT`).
  if (name.key.size() > prefix_.size() && name.key.compare(0, prefix_.size(), prefix_) == 0) {
    const std::string local = name.key.substr(prefix_.size());
    if (plain_identifier(local)) {
      if (const Binding* b = scopes_.find(local)) {
        diags_
            .emit(Code::redefinition, name.span,
                  "`" + local + "` is already the name of a value in this scope",
                  std::string(what) + " defined here")
            .label(b->defined_at, "value `" + local + "` defined here")
            .help("choose another name: the value would be read where the " + std::string(what) +
                  " is meant");
      }
    }
  }
  auto [it, inserted] = ns.emplace(name.key, Defined{id, name.span});
  if (inserted) return true;
  diags_
      .emit(Code::duplicate_name, name.span,
            std::string(what) + " `" + name.key + "` is defined twice", "defined again here")
      .label(it->second.span, "first defined here");
  return false;
}

ir::ProvId Lowerer::provenance(support::Span span) {
  ir::Provenance p;
  p.span = span;
  // The entity's name is the instance path and a local name (`J[12]`: ~8 characters).
  if (generating()) charge(entity_bytes(prefix_.size() + 8), span);  // past it: made, then stop
  p.frames = current_frames(span);
  model_.provenance.push_back(std::move(p));
  return ir::ProvId(static_cast<int32_t>(model_.provenance.size() - 1));
}

const ir::Frames& Lowerer::current_frames(support::Span where) {
  static const ir::Frames kNone;
  if (chain_.empty()) return kNone;
  size_t built = chain_.size();
  while (built > 0 && chain_[built - 1].empty()) --built;
  for (size_t i = built; i < chain_.size(); ++i) {
    const ir::Frames& outer = i == 0 ? kNone : chain_[i - 1];
    chain_[i] =
        outer.within(ir::Frame{context_[i].message, context_[i].span.value_or(support::Span{})});
    if (generating()) charge(ir::Frames::link_bytes(chain_[i].front()), where);
  }
  return chain_.back();
}

void Lowerer::push_context(support::Child frame) {
  diags_.push_context(frame);
  context_.push_back(std::move(frame));
  chain_.emplace_back();
}

void Lowerer::push_frames(const ir::Frames& frames) {
  for (ir::Frame& f : frames.outermost_first())
    diags_.push_context({support::Severity::note, std::move(f.what),
                         f.span.valid() ? std::optional(f.span) : std::nullopt});
}

void Lowerer::pop_context() {
  diags_.pop_context();
  context_.pop_back();
  chain_.pop_back();
}

void Lowerer::defer(Pending::Slot slot, NameRef ref, int32_t owner, int32_t index) {
  if (generating()) charge(sizeof(Pending) + ir::string_heap(ref.key.size()), ref.span);
  pending_.push_back(Pending{slot, std::move(ref), owner, index, current_frames(ref.span)});
}

Positional::Positional(const syntax::Stmt& s) {
  for (const auto& a : s.args) {
    if (a.is_flag || !a.key.empty()) continue;
    if (size_ < kInline) {
      inline_[size_] = &a;
    } else {
      if (size_ == kInline) heap_.assign(inline_, inline_ + kInline);
      heap_.push_back(&a);
    }
    ++size_;
  }
}

namespace {
/// `form` with `{KIND}` replaced by the statement's kind word in upper case.
std::string expand_form(std::string_view form, const std::string& head) {
  std::string out(form);
  const size_t at = out.find("{KIND}");
  if (at == std::string::npos) return out;
  std::string kind = head;
  for (char& c : kind) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out.replace(at, 6, kind);
}
struct ArgumentHint {
  support::Span where;
  std::string label, help;
};

// A flag word written without its slash (`J1 = JOINT 0 0 0 1 GROUNDED`) is read as an argument.
std::optional<ArgumentHint> missing_slash_hint(const Positional& pos) {
  for (const auto* a : pos) {
    if (!a->value || a->value->kind != syntax::ExprKind::name) continue;
    std::string word(a->value->text);
    for (char& c : word) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (const char* flag : {"GROUNDED", "GROUND", "FIXED", "HINGE", "SLIDER"})
      if (word == flag)
        return ArgumentHint{a->value->span, "a flag without its `/`",
                            "flags start with a slash: write `/" + word + "`"};
  }
  return std::nullopt;
}

// On a wrong argument count: a bare name right after a plain number is most likely a unit
// that sinew does not know (`1 GN`), which made it a separate argument.
std::optional<std::string> unknown_unit_hint(const Positional& pos, support::Span& where) {
  for (size_t i = 1; i < pos.size(); ++i) {
    if (!pos[i - 1]->value || !pos[i]->value) continue;
    const syntax::Expr& num = *pos[i - 1]->value;
    const syntax::Expr& name = *pos[i]->value;
    if (num.kind != syntax::ExprKind::number || !num.unit.empty() ||
        name.kind != syntax::ExprKind::name || name.text.size() > 12 || num.text.size() > 24 ||
        find_unit(name.text))
      continue;  // (a unit is a short word: a long name is something else)
    where = name.span;
    return "`" + std::string(name.text) + "` after `" + std::string(num.text) +
           "` is read as an argument of its own: it is not a unit (the units are mm, cm, m, N, "
           "kN, Pa, kPa, MPa, GPa, N/mm^2, N/mm, deg, rad)";
  }
  return std::nullopt;
}

}  // namespace

const syntax::Arg* Lowerer::keyword(const syntax::Stmt& s, std::string_view key) const {
  for (const auto& a : s.args)
    if (!a.is_flag && a.key == key) return &a;
  return nullptr;
}

bool Lowerer::check_args(const syntax::Stmt& s, size_t min_positional, size_t max_positional,
                         std::initializer_list<std::string_view> keys, std::string_view form) {
  bool ok = true;
  size_t count = 0;
  for (const auto& a : s.args) count += !a.is_flag && a.key.empty();
  if (count < min_positional || count > max_positional) {
    const auto pos = positional(s);  // only on the error path
    std::string expected = min_positional == max_positional ? std::to_string(min_positional)
                           : min_positional == 0 ? "at most " + std::to_string(max_positional)
                                                 : std::to_string(min_positional) + " to " +
                                                       std::to_string(max_positional);
    support::Span where = s.head_span;
    if (pos.size() > max_positional) where = pos[max_positional]->span;
    if (pos.size() > max_positional) where.end = pos.back()->span.end;
    auto b = diags_.emit(Code::wrong_argument_count, where,
                         "`" + s.head + "` takes " + expected + " arguments, " +
                             std::to_string(pos.size()) + (pos.size() == 1 ? " was" : " were") +
                             " given",
                         pos.size() > max_positional ? "extra arguments" : "too few arguments");
    b.note("the form is `" + expand_form(form, s.head) + "`");
    support::Span unit_at;
    if (auto flag = missing_slash_hint(pos))
      b.label(flag->where, flag->label).help(flag->help);
    else if (auto hint = unknown_unit_hint(pos, unit_at))
      b.label(unit_at, "not a unit").help(*hint);
    ok = false;
  }
  for (const auto& a : s.args) {
    if (a.is_flag || a.key.empty()) continue;
    if (std::find(keys.begin(), keys.end(), a.key) != keys.end()) continue;
    const std::vector<std::string> allowed(keys.begin(), keys.end());  // only on the error path
    auto b = diags_.emit(Code::unknown_argument, a.key_span,
                         "`" + s.head + "` has no argument `" + a.key + "`", "unknown argument");
    if (auto close = support::closest_name(a.key, allowed))
      b.fix_if(a.key_span, a.key, *close, "did you mean `" + *close + "`?");
    ok = false;
  }
  return ok;
}

void Lowerer::override_param(const syntax::Stmt& s, Value& value, const std::string& unit) {
  for (size_t i = 0; i < opt_.sets.size(); ++i) {
    const Override& o = opt_.sets[i];
    if (o.name != s.name) continue;
    if (override_used_.size() < opt_.sets.size()) override_used_.resize(opt_.sets.size(), false);
    override_used_[i] = true;
    support::FileId f = sm_.add("--set " + o.name, o.value);
    auto e = grammar::parse_expression(f, sm_, diags_);
    if (!e) return;
    auto x = eval_.scalar(*e, value.dim, unit, "the value of `" + o.name + "`");
    if (!x) {
      diags_
          .emit(Code::bad_override, o.span, "bad value for param `" + o.name + "`",
                "from the command line")
          .label(s.value->span, "declared as " + describe(value));
      return;
    }
    value.x = *x;
  }
}

}  // namespace sinew::frontend
