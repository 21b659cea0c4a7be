// Statements beyond the legacy netlist: surfaces, variants, cases and their commands, reports.
#include <algorithm>
#include <cmath>

#include "frontend/direction.hpp"
#include "frontend/lower.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Stmt;

// S = SPHERE (x, y, z) R | SPHERE R anchor=J
// C = CYLINDER (x, y, z) (ax, ay, az) R | CYLINDER R anchor=(A, B) | CYLINDER R bone=B1
void Lowerer::surface(const Stmt& s, const NameRef& name, bool sphere) {
  // A surface with an error is still defined (id -1): its uses are not reported as unknown.
  if (!make_surface(s, name, sphere) && !surfaces_.count(name.key))
    define(surfaces_, name, -1, "surface");
}

bool Lowerer::make_surface(const Stmt& s, const NameRef& name, bool sphere) {
  const char* form = sphere
                         ? "S = SPHERE (x, y, z) R | S = SPHERE R anchor=J"
                         : "C = CYLINDER (x, y, z) (ax, ay, az) R | C = CYLINDER R anchor=(A, B)";
  const syntax::Arg* anchor = keyword(s, "anchor");
  const syntax::Arg* bone = sphere ? nullptr : keyword(s, "bone");
  size_t fixed_args = sphere ? 2 : 3;
  size_t want = (anchor || bone) ? 1 : fixed_args;
  bool ok = check_args(s, want, want,
                       sphere ? std::initializer_list<std::string_view>{"anchor"}
                              : std::initializer_list<std::string_view>{"anchor", "bone"},
                       form);
  if (!ok) return false;
  auto pos = positional(s);
  ir::Surface surf;
  surf.name = name.key;
  surf.kind = sphere ? ir::SurfaceKind::sphere : ir::SurfaceKind::cylinder;
  auto r = eval_.scalar(*pos.back()->value, dims::length, "mm", "a surface radius");
  if (!r) return false;
  if (*r <= 0) {
    diags_.emit(Code::non_positive, pos.back()->value->span, "a surface radius must be positive",
                "not positive");
    return false;
  }
  surf.radius = *r;
  if (want == fixed_args) {
    auto c = eval_.vector(*pos[0]->value, dims::length, "mm", "a centre");
    if (!c) return false;
    surf.center = *c;
    if (!sphere) {
      auto ax = eval_.vector(*pos[1]->value, dims::none, "", "a cylinder axis");
      if (!ax) return false;
      auto unit = unit_direction(*ax);
      if (!unit) {
        diags_.emit(Code::non_positive, pos[1]->value->span, "an axis must not be zero", "zero");
        return false;
      }
      surf.axis = *unit;
    }
  }
  int32_t id = static_cast<int32_t>(model_.surfaces.size());
  std::vector<NameRef> anchors;
  if (anchor) {
    if (!via_refs(*anchor, anchors)) return false;
    size_t need = sphere ? 1 : 2;
    if (anchors.size() != need) {
      diags_.emit(
          Code::wrong_argument_count, anchor->value->span,
          sphere ? "a sphere is anchored to one node" : "a cylinder is anchored to two nodes",
          "wrong number of nodes");
      return false;
    }
    if (need == 2 && anchors[0].key == anchors[1].key) {
      diags_
          .emit(Code::self_loop, anchor->value->span,
                "a cylinder's axis needs two different nodes: both anchors are `" + anchors[0].key +
                    "`",
                "the same node twice")
          .help("anchor it to the two ends of its axis: `anchor=(A, B)`");
      return false;
    }
  }
  std::optional<NameRef> bone_ref;
  if (bone) {
    // A cylinder along a bone: anchored to the bone's end nodes, resolved with the bone.
    bone_ref = node_ref(*bone->value, "`bone`");
    if (!bone_ref) return false;
  }
  if (!define(surfaces_, name, id, "surface")) return false;
  if (bone_ref) bone_cylinders_.push_back({id, std::move(*bone_ref)});
  for (size_t i = 0; i < anchors.size(); ++i)
    defer(Pending::surface_anchor, anchors[i], id, static_cast<int32_t>(i));
  surf.prov = provenance(s.span);
  model_.surfaces.push_back(std::move(surf));
  return true;
}

// variant NAME = a | b | c — binds NAME to the chosen choice as a string.
void Lowerer::variant(const Stmt& s) {
  check_value_name(s.name, s.name_span);
  if (!check_top_level(s, "variant")) {
    Binding failed;
    failed.defined_at = s.name_span;
    failed.failed = true;  // its uses stay silent
    scopes_.bind(s.name, failed);
    return;
  }
  ir::Variant v;
  v.name = s.name;
  v.choices = s.choices;
  v.chosen = s.choices.front();
  for (size_t i = 0; i < opt_.variants.size(); ++i) {
    const Override& o = opt_.variants[i];
    if (o.name != s.name) continue;
    if (variant_used_.size() < opt_.variants.size())
      variant_used_.resize(opt_.variants.size(), false);
    variant_used_[i] = true;
    if (std::find(s.choices.begin(), s.choices.end(), o.value) == s.choices.end()) {
      std::string list;
      for (const auto& c : s.choices) list += (list.empty() ? "`" : ", `") + c + "`";
      auto b = diags_.emit(Code::unknown_variant_choice, o.span,
                           "`" + o.value + "` is not a choice of variant `" + s.name + "`",
                           "not a choice");
      b.label(s.name_span, "the choices are " + list);
      if (auto close = support::closest_name(o.value, s.choices))
        b.help("did you mean `" + *close + "`?");
      continue;
    }
    v.chosen = o.value;
  }
  for (size_t i = 1; i < s.choices.size(); ++i) {
    for (size_t k = 0; k < i; ++k) {
      if (s.choices[i] != s.choices[k]) continue;
      diags_
          .emit(Code::duplicate_name, s.choice_spans[i],
                "choice `" + s.choices[i] + "` is listed twice", "again here")
          .label(s.choice_spans[k], "first listed here");
    }
  }
  Binding b;
  b.value = Value::string(v.chosen);
  b.value.variant = static_cast<int32_t>(model_.variants.size());
  b.defined_at = s.name_span;
  b.is_variant = true;
  b.index = model_.variants.size();
  v.used = false;
  if (Binding* old = scopes_.bind(s.name, b)) {
    diags_
        .emit(Code::redefinition, s.name_span, "`" + s.name + "` is already defined",
              "defined again here")
        .label(old->defined_at, "first defined here");
    return;
  }
  v.prov = provenance(s.span);
  model_.variants.push_back(std::move(v));
}

// The name of a case: `I`, or in a loop `w[i]` -> "w[2]" (`w[i][j]` too), as `J[i]` names a
// node; not prefixed inside a submodel, as a plain case name is not.
std::optional<std::string> Lowerer::case_name(const syntax::Expr& e) {
  if (e.kind == syntax::ExprKind::name) return e.text;
  if (e.kind != syntax::ExprKind::index) {
    diags_.emit(Code::wrong_type, e.span, "a case name is a name or an indexed name like `w[i]`",
                "not a case name");
    return std::nullopt;
  }
  auto base = case_name(*e.operands[0]);
  if (!base) return std::nullopt;
  auto i = eval_.integer(*e.operands[1], "an index");
  if (!i) return std::nullopt;
  return *base + "[" + std::to_string(*i) + "]";
}

// case NAME { mode ..., force M F, length M L, activation M a, load J (fx, fy, fz) }
void Lowerer::case_block(const Stmt& s) {
  if (current_case_ >= 0) {
    diags_.emit(Code::misplaced_statement, s.span, "a case cannot be inside another case",
                "nested case");
    return;
  }
  auto name = s.target ? case_name(*s.target) : std::optional<std::string>(s.name);
  if (!name) return;
  support::Span at = s.target ? s.target->span : s.name_span;
  auto [first, fresh] = case_spans_.emplace(*name, at);
  if (!fresh) {
    diags_.emit(Code::duplicate_name, at, "case `" + *name + "` is defined twice", "again here")
        .label(first->second, "first defined here");
    return;
  }
  ir::LoadCase lc;
  lc.name = *name;
  lc.prov = provenance(s.span);
  model_.cases.push_back(std::move(lc));
  current_case_ = static_cast<int32_t>(model_.cases.size() - 1);
  case_mode_span_.reset();
  scopes_.push();
  stmts(s.body);
  scopes_.pop();
  current_case_ = -1;
}

}  // namespace sinew::frontend
