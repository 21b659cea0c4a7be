// The end of lowering: deferred references resolved by name (hash maps, so linear time),
// then the checks that need the whole model.
#include <fmt/format.h>

#include <algorithm>

#include "frontend/lower.hpp"

namespace sinew::frontend {

using support::Code;

namespace {
/// At most this many "did you mean" searches (each scans every name).
constexpr int kSuggestionBudget = 20;

std::vector<std::string> names_of(const std::unordered_map<std::string, Defined>& ns) {
  std::vector<std::string> out;
  out.reserve(ns.size());
  for (const auto& [name, d] : ns) out.push_back(name);
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

bool Lowerer::broken(const std::string& key) const {
  if (broken_names_.empty()) return false;
  for (size_t i = 0; i < key.size(); ++i)
    if ((key[i] == '.' || key[i] == '[') && broken_names_.count(key.substr(0, i))) return true;
  return broken_names_.count(key) > 0;
}

const char* Lowerer::other_kind(const std::string& key, const NameSpace* wanted) const {
  if (wanted != &nodes_ && nodes_.count(key)) return "a joint (a node)";
  if (wanted != &elements_ && elements_.count(key)) return "an element";
  if (wanted != &surfaces_ && surfaces_.count(key)) return "a surface";
  return nullptr;
}

support::Span Lowerer::other_span(const std::string& key) const {
  for (const NameSpace* ns : {&nodes_, &elements_, &surfaces_})
    if (auto it = ns->find(key); it != ns->end()) return it->second.span;
  return {};
}

void Lowerer::resolve(const Pending& p) {
  bool want_element = p.slot == Pending::insertion_bone || p.slot == Pending::case_muscle ||
                      p.slot == Pending::report;
  bool want_surface = p.slot == Pending::wrap_surface || p.slot == Pending::node_contact;
  const auto& ns = want_element ? elements_ : want_surface ? surfaces_ : nodes_;
  auto it = ns.find(p.ref.key);
  if (it == ns.end() && broken(p.ref.key)) return;  // its definition's error says it all
  if (it == ns.end()) {
    // Re-enter the frames the reference was made in, so the error says how it was reached.
    push_frames(p.context);
    const char* what = want_element ? "element" : want_surface ? "surface" : "joint";
    Code code = want_element || want_surface ? Code::unknown_name : Code::unknown_joint;
    auto b = diags_.emit(code, p.ref.span, std::string("unknown ") + what + " `" + p.ref.key + "`",
                         "not defined");
    if (const char* other = other_kind(p.ref.key, &ns)) {
      b.label(other_span(p.ref.key), std::string("`") + p.ref.key + "` is " + other);
      b.help(std::string("this place takes ") + (want_element   ? "an element"
                                                 : want_surface ? "a surface"
                                                                : "a joint (a node)"));
    } else if (suggestions_left_ > 0) {
      --suggestions_left_;
      if (auto close = support::closest_name(p.ref.key, names_of(ns)))
        b.fix_if(p.ref.span, p.ref.key, *close, "did you mean `" + *close + "`?");
    }
    b.commit();
    for (size_t i = 0; i < p.context.size(); ++i) diags_.pop_context();
    return;
  }
  int32_t id = it->second.id;
  if (id < 0) return;  // its definition had an error, reported there
  switch (p.slot) {
    case Pending::element_path:
      model_.elements[static_cast<size_t>(p.owner)].path[static_cast<size_t>(p.index)] =
          ir::NodeId(id);
      break;
    case Pending::insertion_bone:
      if (!is_bone(id, p.ref, "an insertion")) break;
      model_.nodes[static_cast<size_t>(p.owner)].bone = ir::ElementId(id);
      break;
    case Pending::wrap_surface:
      model_.elements[static_cast<size_t>(p.owner)].wraps[static_cast<size_t>(p.index)].surface =
          ir::SurfaceId(id);
      break;
    case Pending::node_contact:
      model_.nodes[static_cast<size_t>(p.owner)].contacts.push_back(ir::SurfaceId(id));
      break;
    case Pending::surface_anchor: {
      auto& s = model_.surfaces[static_cast<size_t>(p.owner)];
      (p.index == 0 ? s.anchor_a : s.anchor_b) = ir::NodeId(id);
      break;
    }
    case Pending::case_muscle: {
      auto& setting =
          model_.cases[static_cast<size_t>(p.owner)].muscles[static_cast<size_t>(p.index)];
      setting.element = ir::ElementId(id);
      check_muscle_setting(setting, p.ref);
      check_repeated_setting(setting, p.owner, p.ref);
      break;
    }
    case Pending::case_load:
      model_.cases[static_cast<size_t>(p.owner)].loads[static_cast<size_t>(p.index)].node =
          ir::NodeId(id);
      break;
    case Pending::report:
      model_.reports[static_cast<size_t>(p.index)] = ir::ElementId(id);
      break;
  }
}

bool Lowerer::is_bone(int32_t element, const NameRef& ref, std::string_view what) {
  const ir::Element& e = model_.elements[static_cast<size_t>(element)];
  if (e.kind == ir::ElementKind::bone) return true;
  diags_
      .emit(
          Code::wrong_type, ref.span,
          "`bone=` must name a BONE: `" + ref.key + "` is a " + std::string(ir::to_string(e.kind)),
          "not a bone")
      .note(std::string(what) + " lies along a bone, the rigid link between two joints");
  return false;
}

// A case that sets one muscle's force (length, activation) twice used to keep the last line
// silently; which one the user meant is theirs to say.
void Lowerer::check_repeated_setting(const ir::MuscleSetting& setting, int32_t owner,
                                     const NameRef& ref) {
  const int what = setting.force ? 0 : setting.rest_length ? 1 : 2;
  const char* word = what == 0 ? "force" : what == 1 ? "length" : "activation";
  auto [first, fresh] =
      muscle_settings_.emplace(std::tuple(owner, setting.element.value, what), ref.span);
  if (fresh) return;
  diags_
      .emit(Code::repeated_setting, ref.span,
            fmt::format("case `{}` sets the {} of `{}` twice",
                        model_.cases[static_cast<size_t>(owner)].name, word, ref.key),
            "set again here")
      .note(fmt::format("first set here: a case holds one `{}` per muscle", word), first->second)
      .help("keep one of the two lines");
}

// `force M F` only drives a force-source law and `activation M a` only a Hill law: on any other
// element the runtime would ignore them, so the answer would silently be the unloaded one.
void Lowerer::check_muscle_setting(const ir::MuscleSetting& setting, const NameRef& ref) {
  const ir::Element& e = model_.element(setting.element);
  const bool force_ok = !setting.force || e.law.kind == ir::LawKind::force_source;
  const bool activation_ok = !setting.activation || e.law.kind == ir::LawKind::hill;
  if (force_ok && activation_ok) return;
  const char* command = force_ok ? "activation" : "force";
  const char* needs = force_ok ? "a Hill muscle (`law=hill(...)`)"
                               : "a force-source muscle (`law=force_source(...)`)";
  diags_
      .emit(Code::wrong_type, ref.span,
            "`" + std::string(command) + "` sets " + needs + ": `" + ref.key + "` is a " +
                std::string(ir::to_string(e.kind)) + " whose law is " +
                std::string(ir::to_string(e.law.kind)),
            "its law ignores this setting")
      .note("the case would be solved as if this line were not there")
      .help(force_ok ? "give the element a Hill law, or set its rest length with `length`"
                     : "give the element `law=force_source(F)`, or set its rest length with "
                       "`length`");
}

// An insertion is placed along its bone: it cannot be one of the bone's own ends.
void Lowerer::check_insertions() {
  for (size_t i = 0; i < model_.nodes.size(); ++i) {
    const ir::Node& n = model_.nodes[i];
    if (n.kind != ir::NodeKind::insertion || !n.bone) continue;
    const ir::Element& bone = model_.element(*n.bone);
    if (std::find(bone.path.begin(), bone.path.end(), ir::NodeId(static_cast<int32_t>(i))) ==
        bone.path.end())
      continue;
    diags_
        .emit(Code::self_loop, model_.prov(n.prov).span,
              "`" + n.name + "` is placed on `" + bone.name + "`, which ends at `" + n.name + "`",
              "inserts on its own bone")
        .help("an insertion lies on a bone between two other joints");
  }
}

namespace {

/// A mirror negates every wrap side before the surfaces are resolved; a sphere's side is the
/// sense about (a - c) x (b - c), which a reflection leaves as it is (docs/physics.md), so
/// the images of sphere wraps get their originals' sides back. Mirrors apply in order, so an
/// image of an image copies an already restored side.
void restore_sphere_sides(ir::Model& m) {
  for (const ir::Mirror& mirror : m.mirrors)
    for (const auto& [original, image] : mirror.elements) {
      const auto& from = m.elements[original.index()].wraps;
      auto& to = m.elements[image.index()].wraps;
      for (size_t k = 0; k < to.size() && k < from.size(); ++k)
        if (to[k].surface.valid() && to[k].surface.index() < m.surfaces.size() &&
            m.surfaces[to[k].surface.index()].kind == ir::SurfaceKind::sphere)
          to[k].side = from[k].side;
    }
}

}  // namespace

void Lowerer::finish() {
  suggestions_left_ = kSuggestionBudget;
  for (const MirrorRequest& r : mirrors_)
    if (!limit_hit_) apply_mirror(r);
  for (const Pending& p : pending_) resolve(p);
  restore_sphere_sides(model_);
  for (const auto& [surface, bone] : bone_cylinders_) {
    auto it = elements_.find(bone.key);
    if (it == elements_.end()) {
      diags_.emit(Code::unknown_name, bone.span, "unknown element `" + bone.key + "`",
                  "not defined");
      continue;
    }
    if (it->second.id < 0 || !is_bone(it->second.id, bone, "a cylinder")) continue;
    const auto& e = model_.elements[static_cast<size_t>(it->second.id)];
    auto& s = model_.surfaces[static_cast<size_t>(surface)];
    s.anchor_a = e.path.front();
    s.anchor_b = e.path.back();
  }
  for (size_t i = 0; i < opt_.variants.size(); ++i) {
    if (i < variant_used_.size() && variant_used_[i]) continue;
    std::vector<std::string> names;
    for (const auto& v : model_.variants) names.push_back(v.name);
    auto b =
        diags_.emit(Code::unknown_variant, opt_.variants[i].span,
                    "the model has no variant `" + opt_.variants[i].name + "`", "not a variant");
    if (auto close = support::closest_name(opt_.variants[i].name, names))
      b.help("did you mean `" + *close + "`?");
  }
  pending_.clear();
  for (size_t i = 0; i < opt_.sets.size(); ++i) {
    if (i < override_used_.size() && override_used_[i]) continue;
    std::vector<std::string> params;
    for (const auto& p : model_.params) params.push_back(p.name);
    auto b = diags_.emit(Code::unknown_override, opt_.sets[i].span,
                         "the model has no param `" + opt_.sets[i].name + "`", "not a param");
    const Binding* let = scopes_.find(opt_.sets[i].name);
    if (let && !let->is_param && !let->is_variant) {
      b.label(let->defined_at, "a `let`, fixed in the model");
      // The fix, when the let's span starts at its keyword: `let` -> `param`.
      const support::Span keyword{let->defined_at.file, let->defined_at.begin,
                                  let->defined_at.begin + 3};
      b.fix_if(keyword, "let", "param",
               "to set it from the command line, declare it `param " + opt_.sets[i].name +
                   " = ...` instead of `let`");
    } else if (auto close = support::closest_name(opt_.sets[i].name, params)) {
      b.help("did you mean `" + *close + "`?");
    }
  }
  for (const auto& e : model_.elements) {
    for (size_t i = 0; i + 1 < e.path.size(); ++i) {
      // (checked despite other errors: a resolved path is all it needs)
      if (e.path[i] != e.path[i + 1] || !e.path[i].valid() ||
          static_cast<size_t>(e.path[i].value) >= model_.nodes.size())
        continue;
      const auto& prov = model_.prov(e.prov);
      push_frames(prov.frames);
      diags_
          .emit(Code::self_loop, prov.span,
                "`" + e.name + "` joins joint `" + model_.node(e.path[i]).name + "` to itself",
                "both ends are the same joint")
          .help("an element needs two different joints");
      for (size_t k = 0; k < prov.frames.size(); ++k) diags_.pop_context();
    }
  }
  if (diags_.error_count() > errors_at_start_) return;
  check_insertions();
  if (diags_.error_count() > errors_at_start_) return;
  for (auto& n : model_.nodes) {
    // A bone (or a joint of its path) lost to an error already reported, a broken statement
    // elsewhere, is unresolved here: nothing to place the insertion on.
    if (n.kind != ir::NodeKind::insertion || !n.bone || !n.bone->valid() ||
        n.bone->index() >= model_.elements.size())
      continue;
    const auto& bone = model_.element(*n.bone);
    const auto placed = [&](ir::NodeId id) {
      return id.valid() && static_cast<size_t>(id.value) < model_.nodes.size();
    };
    if (bone.path.empty() || !placed(bone.path.front()) || !placed(bone.path.back())) continue;
    const auto& a = model_.node(bone.path.front()).position;
    const auto& b = model_.node(bone.path.back()).position;
    for (int k = 0; k < 3; ++k) n.position[k] = (1 - n.t) * a[k] + n.t * b[k];
  }
}

}  // namespace sinew::frontend
