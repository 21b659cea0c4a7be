// JOINT / NODE and the link kinds (BONE, MUSCLE, TENDON, PULLEY, LIGAMENT).
#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>

#include "frontend/direction.hpp"
#include "frontend/lower.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Stmt;

namespace {
std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

bool positive(support::DiagnosticEngine& d, const syntax::Expr& e, double v, const char* what) {
  if (v > 0) return true;
  d.emit(Code::non_positive, e.span, std::string(what) + " must be positive",
         "is " + (v == 0 ? std::string("zero") : std::string("negative")));
  return false;
}
// The solver works with EA = K * pi * R^2 (N): a modulus or radius so extreme that EA
// overflows or underflows is a mistake the user must see, not an internal error later.
bool stiffness_in_range(support::DiagnosticEngine& d, const syntax::Expr& k_expr, double k,
                        const syntax::Expr& r_expr, double r) {
  const double ea = k * std::numbers::pi * r * r;
  if (std::isfinite(ea) && ea >= std::numeric_limits<double>::min()) return true;
  d.emit(Code::bad_number, r_expr.span,
         std::string("the stiffness EA = K * pi * R^2 is too ") + (ea > 1 ? "large" : "small") +
             " to compute with",
         "this radius")
      .label(k_expr.span, "and this modulus")
      .note("EA must be a finite, normal number of newtons; check the units of K and R");
  return false;
}
bool bare(const syntax::Expr& e) { return e.kind == syntax::ExprKind::number && e.unit.empty(); }
bool with_unit(const syntax::Expr& e) {
  return e.kind == syntax::ExprKind::number && !e.unit.empty();
}

// `TENDON A C 49.9 mm 1 0.5 mm`: once some values carry units, a bare one is more likely a
// forgotten unit than a choice of the base unit (a bare modulus is Pa: 1 Pa carries nothing).
void warn_bare_numbers(support::DiagnosticEngine& d, const Positional& pos) {
  struct Slot {
    size_t index;
    const char *unit, *what;
  };
  static constexpr Slot kSlots[] = {
      {2, "mm", "rest length"}, {3, "Pa", "modulus"}, {4, "mm", "radius"}};
  const syntax::Expr* united = nullptr;
  for (const Slot& s : kSlots)
    if (pos[s.index]->value && with_unit(*pos[s.index]->value)) united = pos[s.index]->value.get();
  if (!united) return;
  for (const Slot& s : kSlots) {
    if (!pos[s.index]->value || !bare(*pos[s.index]->value)) continue;
    const syntax::Expr& e = *pos[s.index]->value;
    std::string rescaled;
    with_base_unit(e.text, s.unit, &rescaled);
    d.emit(Code::bare_number, e.span,
           fmt::format("the {} `{}` has no unit and is read as {} {}", s.what, e.text, e.text,
                       s.unit),
           "no unit")
        .label(united->span, "while this value carries one")
        .fix_if(e.span, e.text, with_base_unit(e.text, s.unit),
                fmt::format("write the unit it is read in: `{}`{}", with_base_unit(e.text, s.unit),
                            rescaled.empty() ? "" : " (that is `" + rescaled + "`)"));
  }
}

}  // namespace

// A joint has one kind: two kind flags (`/GROUNDED /HINGE`) are E0207 at the second, with a
// note at the first (the last one used to win silently). The same kind twice (`/GROUNDED
// /FIXED`, a legacy file's doubled `/GROUNDED`) means what it says once and is accepted.
bool Lowerer::apply_node_flags(const Stmt& s, ir::Node& n) {
  bool ok = true;
  const syntax::Arg* kind_flag = nullptr;
  for (const auto& a : s.args) {
    if (!a.is_flag) continue;
    std::string f = upper(a.key);
    std::optional<ir::NodeKind> kind;
    if (f == "GROUNDED" || f == "GROUND" || f == "FIXED") {
      kind = ir::NodeKind::grounded;
    } else if (f == "HINGE") {
      kind = ir::NodeKind::hinge;
    } else if (f == "SLIDER") {
      kind = ir::NodeKind::slider;
    } else {
      auto b = diags_.emit(Code::unknown_flag, a.span, "unknown flag `/" + a.key + "`",
                           "not a joint flag");
      if (auto close = support::closest_name(f, {"GROUNDED", "HINGE", "SLIDER"}))
        b.fix_if(a.span, "/" + a.key, "/" + *close, "did you mean `/" + *close + "`?");
      ok = false;
      continue;
    }
    if (kind_flag && *kind != n.kind) {
      diags_
          .emit(Code::unknown_flag, a.span,
                "a joint has one kind: `/" + a.key + "` conflicts with `/" + kind_flag->key + "`",
                "second kind flag")
          .note("`/" + kind_flag->key + "` already made it a " +
                    std::string(ir::to_string(n.kind)) + " joint",
                kind_flag->span)
          .help("keep one of `/" + kind_flag->key + "` and `/" + a.key + "`");
      ok = false;
      continue;
    }
    if (!kind_flag) kind_flag = &a;
    n.kind = *kind;
  }
  return ok;
}

// `flexion=(x, y, z)`: the flexion axis of the ball joint at this node (its moment arms, torques
// and sweeps); a hinge turns about its `axis`, a slider and an insertion are no joint's centre.
bool Lowerer::apply_flexion(const syntax::Arg& a, bool insertion, ir::Node& n) {
  auto v = eval_.vector(*a.value, dims::none, "", "a flexion axis");
  if (!v) return false;
  const std::optional<ir::Vec3> unit = unit_direction(*v);
  if (!unit) {
    diags_.emit(Code::non_positive, a.value->span, "a flexion axis must not be zero",
                "zero vector");
    return false;
  }
  if (insertion || n.kind == ir::NodeKind::hinge || n.kind == ir::NodeKind::slider) {
    const std::string kind = insertion ? "an insertion" : "a " + std::string(ir::to_string(n.kind));
    auto d = diags_.emit(Code::unknown_argument, a.key_span,
                         "`flexion` declares a ball joint's axis", "this joint is " + kind);
    if (n.kind == ir::NodeKind::hinge) d.help("a hinge turns about its `axis=`: remove `flexion`");
    return false;
  }
  n.flexion = *unit;
  return true;
}

// An insertion (`bone=B t=0.3`) is placed by the bone: coordinates written with it, and a `t=`
// without `bone=`, used to be ignored silently (E0203 at the coordinates, E0309 at `t`).
bool Lowerer::insertion_form(const Stmt& s, const Positional& pos, const syntax::Arg* bone) {
  if (!bone) {
    const syntax::Arg* t = keyword(s, "t");
    if (!t) return true;
    diags_
        .emit(Code::unknown_argument, t->key_span, "`t` places an insertion along its `bone=`",
              "no `bone=` on this joint")
        .help("add `bone=B` (and drop the coordinates), or remove `t`");
    return false;
  }
  if (pos.empty()) return true;
  support::Span where = pos[0]->span;
  where.end = pos.back()->span.end;
  diags_
      .emit(Code::wrong_argument_count, where,
            "an insertion takes no coordinates: `bone=` and `t=` place it",
            pos.size() == 1 ? "1 positional argument"
                            : std::to_string(pos.size()) + " positional arguments")
      .label(bone->key_span, "an insertion on this bone")
      .note("the form is `NAME = JOINT bone=B t=T [radius=R]`");
  return false;
}

// NAME = JOINT X Y Z R [/FLAGS] | NAME = JOINT (x, y, z) R — lengths in mm when bare.
void Lowerer::joint(const Stmt& s, const NameRef& name) {
  bool ok = check_unit_words(s, 4) &&
            check_args(s, 0, 4, {"axis", "flexion", "bone", "t", "contact", "radius", "at"},
                       "NAME = JOINT X Y Z R [/FLAGS]");
  auto pos = positional(s);
  ir::Node n;
  n.name = name.key;
  const syntax::Arg* bone = keyword(s, "bone");
  ok = insertion_form(s, pos, bone) && ok;
  if (pos.size() == 4) {
    for (size_t i = 0; i < 3; ++i) {
      auto x = eval_.scalar(*pos[i]->value, dims::length, "mm", "a coordinate");
      ok = ok && x.has_value();
      if (x) n.position[i] = *x;
    }
    auto r = eval_.scalar(*pos[3]->value, dims::length, "mm", "a joint radius");
    ok = ok && r && positive(diags_, *pos[3]->value, *r, "a joint radius");
    if (r) n.radius = *r;
  } else if (pos.size() == 2 || pos.size() == 1) {
    auto p = eval_.vector(*pos[0]->value, dims::length, "mm", "a position");
    ok = ok && p.has_value();
    if (p) n.position = *p;
    if (pos.size() == 2) {
      auto r = eval_.scalar(*pos[1]->value, dims::length, "mm", "a joint radius");
      ok = ok && r && positive(diags_, *pos[1]->value, *r, "a joint radius");
      if (r) n.radius = *r;
    }
  } else if (!(pos.empty() && bone) && pos.size() <= 4) {
    diags_
        .emit(Code::wrong_argument_count, s.head_span,
              "`" + s.head + "` takes 4 arguments (X Y Z R), " + std::to_string(pos.size()) +
                  (pos.size() == 1 ? " was" : " were") + " given",
              "wrong number of arguments")
        .note("the form is `NAME = JOINT X Y Z R [/FLAGS]` or `NAME = JOINT (x, y, z) R`");
    ok = false;
  }
  if (const syntax::Arg* r = keyword(s, "radius")) {
    auto x = eval_.scalar(*r->value, dims::length, "mm", "a joint radius");
    ok = ok && x && positive(diags_, *r->value, *x, "a joint radius");
    if (x) n.radius = *x;
  }
  // After a flag error the kind is a guess: no follow-on errors about `axis` from it.
  const bool flags_ok = apply_node_flags(s, n);
  ok = flags_ok && ok;
  if (const syntax::Arg* ax = keyword(s, "axis")) {
    auto v = eval_.vector(*ax->value, dims::none, "", "an axis");
    std::optional<ir::Vec3> unit = v ? unit_direction(*v) : std::nullopt;
    if (v && !unit)
      diags_.emit(Code::non_positive, ax->value->span, "an axis must not be zero", "zero vector");
    ok = ok && unit.has_value();
    if (unit) n.axis = *unit;
    if (flags_ok && n.kind != ir::NodeKind::hinge && n.kind != ir::NodeKind::slider) {
      diags_.emit(Code::unknown_argument, ax->key_span, "`axis` needs `/HINGE` or `/SLIDER`",
                  "this joint is " + std::string(ir::to_string(n.kind)));
      ok = false;
    }
  }
  if (const syntax::Arg* fx = keyword(s, "flexion"))
    ok = apply_flexion(*fx, bone != nullptr, n) && ok;
  if (flags_ok && (n.kind == ir::NodeKind::hinge || n.kind == ir::NodeKind::slider) &&
      !keyword(s, "axis")) {
    diags_.emit(Code::missing_argument, s.span, "a hinge or slider needs `axis=(x, y, z)`",
                "no axis");
    ok = false;
  }
  int32_t id = static_cast<int32_t>(model_.nodes.size());
  std::optional<NameRef> bone_ref;
  if (bone) {
    n.kind = ir::NodeKind::insertion;
    bone_ref = node_ref(*bone->value, "`bone`");
    ok = ok && bone_ref.has_value();
    const syntax::Arg* t = keyword(s, "t");
    if (!t) {
      diags_.emit(Code::missing_argument, s.span, "an insertion needs `t=` (0..1 along the bone)",
                  "no t");
      ok = false;
    } else if (auto tv = eval_.scalar(*t->value, dims::none, "", "`t`")) {
      if (*tv < 0 || *tv > 1) {
        diags_.emit(Code::non_positive, t->value->span, "`t` must be between 0 and 1",
                    "out of range");
        ok = false;
      }
      n.t = *tv;
    } else {
      ok = false;
    }
  }
  // References that write into the node are deferred only once it exists: a joint with an
  // error is not added, and a reference to its id would point past the end.
  std::vector<NameRef> contacts;
  if (const syntax::Arg* c = keyword(s, "contact"))
    contact_refs(*c, contacts);  // a bad one: just dropped
  if (!define(nodes_, name, ok ? id : -1, "joint") || !ok) return;
  n.prov = provenance(s.span);
  model_.nodes.push_back(std::move(n));
  if (bone_ref) defer(Pending::insertion_bone, std::move(*bone_ref), id, -1);
  for (size_t i = 0; i < contacts.size(); ++i)
    defer(Pending::node_contact, std::move(contacts[i]), id, static_cast<int32_t>(i));
}

// NAME = KIND Ja Jb L K R [via=(..)] [law=..]: L rest length (mm), K modulus (Pa), R radius (mm).
void Lowerer::link(const Stmt& s, const NameRef& name, ir::ElementKind kind) {
  bool ok = check_unit_words(s, 5) &&
            check_args(s, 5, 5, {"via", "law", "wrap", "over"}, "NAME = {KIND} Ja Jb L K R");
  for (const auto& a : s.args) {
    if (!a.is_flag) continue;
    diags_.emit(Code::unknown_flag, a.span, "unknown flag `/" + a.key + "`", "links take no flags");
    ok = false;
  }
  if (!ok) {  // still defined (id -1): its uses are not reported as unknown
    define(elements_, name, -1, "link");
    return;
  }
  auto pos = positional(s);
  warn_bare_numbers(diags_, pos);
  auto a = node_ref(*pos[0]->value, "a joint");
  auto b = node_ref(*pos[1]->value, "a joint");
  auto L = eval_.scalar(*pos[2]->value, dims::length, "mm", "a rest length");
  auto K = eval_.scalar(*pos[3]->value, dims::modulus, "Pa", "K (the modulus)");
  auto R = eval_.scalar(*pos[4]->value, dims::length, "mm", "a radius");
  ok = a && b && L && K && R;
  if (L) ok = positive(diags_, *pos[2]->value, *L, "a rest length") && ok;
  if (K) ok = positive(diags_, *pos[3]->value, *K, "a modulus") && ok;
  if (R) ok = positive(diags_, *pos[4]->value, *R, "a radius") && ok;
  if (ok) ok = stiffness_in_range(diags_, *pos[3]->value, *K, *pos[4]->value, *R);
  std::vector<NameRef> path{};
  path.reserve(2);
  if (a) path.push_back(*a);
  if (const syntax::Arg* via = keyword(s, "via")) ok = via_refs(*via, path) && ok;
  if (b) path.push_back(*b);
  ir::Element e;
  e.name = name.key;
  e.kind = kind;
  if (ok) {
    e.rest_length = *L;
    e.modulus = *K;
    e.radius = *R;
    e.law.ea = *K * std::numbers::pi * *R * *R;
    e.law.kind = kind == ir::ElementKind::bone     ? ir::LawKind::linear
                 : kind == ir::ElementKind::muscle ? ir::LawKind::length_actuator
                                                   : ir::LawKind::tension_linear;
  }
  if (const syntax::Arg* law = keyword(s, "law")) ok = apply_law(*law, e) && ok;
  int32_t id = static_cast<int32_t>(model_.elements.size());
  if (!define(elements_, name, ok ? id : -1, "link") || !ok) return;
  e.path.resize(path.size());
  for (size_t i = 0; i < path.size(); ++i)
    defer(Pending::element_path, std::move(path[i]), id, static_cast<int32_t>(i));
  if (const syntax::Arg* w = keyword(s, "wrap")) wrap_refs(*w, e, id);
  e.prov = provenance(s.span);
  model_.elements.push_back(std::move(e));
}

}  // namespace sinew::frontend
