#include "ir/verify.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <unordered_set>

namespace sinew::ir {
namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
bool zero(const Vec3& v) { return v[0] == 0 && v[1] == 0 && v[2] == 0; }
bool unit(const Vec3& v) { return finite(v) && std::abs(norm(v) - 1) < 1e-9; }

// Laws whose stiffness EA must be positive (the others take their force from elsewhere).
bool needs_stiffness(LawKind k) {
  return k == LawKind::linear || k == LawKind::tension_linear || k == LawKind::toe_linear ||
         k == LawKind::length_actuator;
}

class Verifier {
 public:
  Verifier(const Model& m, support::DiagnosticEngine& d) : m_(m), diags_(d) {}

  bool run() {
    check_provenance();
    for (size_t i = 0; i < m_.nodes.size(); ++i) check_node(i);
    for (size_t i = 0; i < m_.elements.size(); ++i) check_element(i);
    for (size_t i = 0; i < m_.surfaces.size(); ++i) check_surface(i);
    for (size_t i = 0; i < m_.cases.size(); ++i) check_case(i);
    check_names();
    check_reports_params_variants();
    check_mirrors();
    return ok_;
  }

 private:
  // Reports one broken invariant at the entity's statement when its provenance is usable.
  void fail(ProvId prov, std::string message) {
    ok_ = false;
    support::Span span;
    if (prov.valid() && prov.index() < m_.provenance.size() && span_ok(m_.prov(prov).span))
      span = m_.prov(prov).span;
    diags_.emit(support::Code::internal_error, span, "internal error: " + std::move(message))
        .note("the IR failed verification: this is a bug in sinew, not in the model")
        .help("`sinew ir FILE --format json` shows the IR; please report it");
  }

  bool span_ok(const support::Span& s) const {
    if (!s.valid()) return true;  // generated entities may have no span
    if (static_cast<size_t>(s.file.value) >= diags_.sources().size()) return false;
    return s.begin <= s.end && s.end <= diags_.sources().file(s.file).text().size();
  }

  bool node_ok(NodeId id) const { return id.valid() && id.index() < m_.nodes.size(); }
  bool element_ok(ElementId id) const { return id.valid() && id.index() < m_.elements.size(); }
  bool surface_ok(SurfaceId id) const { return id.valid() && id.index() < m_.surfaces.size(); }

  void check_prov_id(ProvId prov, std::string_view what) {
    if (!prov.valid() || prov.index() >= m_.provenance.size())
      fail(ProvId{}, fmt::format("{} has provenance id {} out of range (0..{})", what, prov.value,
                                 m_.provenance.size()));
  }

  void check_provenance() {
    for (size_t i = 0; i < m_.provenance.size(); ++i) {
      const Provenance& p = m_.provenance[i];
      if (!span_ok(p.span))
        fail(ProvId{}, fmt::format("provenance #{} has a span outside its file", i));
      for (const Frame& f : p.frames)
        if (!span_ok(f.span))
          fail(ProvId{}, fmt::format("provenance #{} has a frame span outside its file", i));
    }
  }

  void check_node(size_t i) {
    const Node& n = m_.nodes[i];
    std::string what = fmt::format("node #{} `{}`", i, n.name);
    check_prov_id(n.prov, what);
    if (n.name.empty()) fail(n.prov, fmt::format("node #{} has no name", i));
    if (!finite(n.position)) fail(n.prov, what + " has a non-finite position");
    if (!std::isfinite(n.radius) || n.radius < 0)
      fail(n.prov, what + " has a negative or non-finite radius");
    if (!finite(n.axis)) fail(n.prov, what + " has a non-finite axis");
    bool axial = n.kind == NodeKind::hinge || n.kind == NodeKind::slider;
    if (axial && !zero(n.axis) && !unit(n.axis))
      fail(n.prov, what + " has an axis that is not a unit vector");
    if (!finite(n.flexion) || (!zero(n.flexion) && !unit(n.flexion)))
      fail(n.prov, what + " has a flexion axis that is not a unit vector");
    for (SurfaceId s : n.contacts)
      if (!surface_ok(s))
        fail(n.prov, fmt::format("{} touches surface id {} out of range", what, s.value));
    if (n.kind == NodeKind::insertion) check_insertion(i, what);
  }

  void check_insertion(size_t i, const std::string& what) {
    const Node& n = m_.nodes[i];
    if (!std::isfinite(n.t) || n.t < 0 || n.t > 1)
      fail(n.prov, fmt::format("{} has insertion parameter t = {} outside [0, 1]", what, n.t));
    if (!n.bone || !element_ok(*n.bone)) {
      fail(n.prov, what + " is an insertion without a valid bone element");
      return;
    }
    const Element& bone = m_.element(*n.bone);
    if (bone.kind != ElementKind::bone)
      fail(n.prov, fmt::format("{} inserts on `{}`, which is a {}, not a bone", what, bone.name,
                               to_string(bone.kind)));
    for (NodeId end : bone.path)
      if (end.value == static_cast<int32_t>(i))
        fail(n.prov, fmt::format("{} is an end of its own bone `{}`", what, bone.name));
  }

  void check_element(size_t i) {
    const Element& e = m_.elements[i];
    std::string what = fmt::format("element #{} `{}`", i, e.name);
    check_prov_id(e.prov, what);
    if (e.name.empty()) fail(e.prov, fmt::format("element #{} has no name", i));
    check_path(e, what);
    if (!std::isfinite(e.rest_length) || e.rest_length <= 0)
      fail(e.prov,
           fmt::format("{} has rest length {} mm (must be finite and > 0)", what, e.rest_length));
    if (!std::isfinite(e.modulus) || e.modulus < 0)
      fail(e.prov,
           fmt::format("{} has modulus {} N/mm^2 (must be finite and >= 0)", what, e.modulus));
    if (!std::isfinite(e.radius) || e.radius < 0)
      fail(e.prov, fmt::format("{} has radius {} mm (must be finite and >= 0)", what, e.radius));
    check_law(e, what);
    for (const Wrap& w : e.wraps) check_wrap(e, w, what);
  }

  void check_path(const Element& e, const std::string& what) {
    if (e.path.size() < 2)
      fail(e.prov, fmt::format("{} has a path of {} node(s) (needs >= 2)", what, e.path.size()));
    for (size_t k = 0; k < e.path.size(); ++k) {
      if (!node_ok(e.path[k])) {
        fail(e.prov,
             fmt::format("{} path[{}] is node id {} out of range", what, k, e.path[k].value));
      } else if (k > 0 && e.path[k] == e.path[k - 1]) {
        fail(e.prov, fmt::format("{} segment {} joins node `{}` to itself", what, k - 1,
                                 m_.node(e.path[k]).name));
      }
    }
  }

  void check_law(const Element& e, const std::string& what) {
    const Law& law = e.law;
    if (!std::isfinite(law.ea) || law.ea < 0 || (needs_stiffness(law.kind) && law.ea <= 0))
      fail(e.prov, fmt::format("{} has EA = {} N for a {} law", what, law.ea, to_string(law.kind)));
    for (double p : law.params)
      if (!std::isfinite(p)) fail(e.prov, what + " has a non-finite law parameter");
    if (law.kind == LawKind::table && law.points.empty())
      fail(e.prov, what + " has a table law with no points");
    for (size_t k = 0; k < law.points.size(); ++k) {
      const auto& pt = law.points[k];
      if (!std::isfinite(pt[0]) || !std::isfinite(pt[1]))
        fail(e.prov, what + " has a non-finite table point");
      if (k > 0 && !(pt[0] > law.points[k - 1][0]))
        fail(e.prov, fmt::format("{} table law strains are not ascending at point {}", what, k));
    }
  }

  void check_wrap(const Element& e, const Wrap& w, const std::string& what) {
    if (e.path.size() < 2 || w.segment >= e.path.size() - 1)
      fail(e.prov, fmt::format("{} wraps segment {}, which does not exist", what, w.segment));
    if (!surface_ok(w.surface))
      fail(e.prov, fmt::format("{} wraps over surface id {} out of range", what, w.surface.value));
    if (w.side < -1 || w.side > 1)
      fail(e.prov, fmt::format("{} has wrap side {}", what, int{w.side}));
  }

  void check_surface(size_t i) {
    const Surface& s = m_.surfaces[i];
    std::string what = fmt::format("surface #{} `{}`", i, s.name);
    check_prov_id(s.prov, what);
    if (!std::isfinite(s.radius) || s.radius <= 0)
      fail(s.prov, fmt::format("{} has radius {} mm (must be finite and > 0)", what, s.radius));
    if (!finite(s.center)) fail(s.prov, what + " has a non-finite centre");
    if (s.anchor_a && !node_ok(*s.anchor_a))
      fail(s.prov, what + " is anchored to a node out of range");
    if (s.anchor_b && !node_ok(*s.anchor_b))
      fail(s.prov, what + " is anchored to a node out of range");
    if (s.kind == SurfaceKind::sphere && s.anchor_b)
      fail(s.prov, what + " is a sphere with two anchors");
    if (s.anchor_a && s.anchor_b && *s.anchor_a == *s.anchor_b)
      fail(s.prov, what + " has both anchors on the same node");
    bool fixed_axis = s.kind == SurfaceKind::cylinder && !s.anchor_b;
    if (fixed_axis && !unit(s.axis))
      fail(s.prov, what + " is a cylinder whose axis is not a unit vector");
  }

  void check_case(size_t i) {
    const LoadCase& c = m_.cases[i];
    std::string what = fmt::format("case #{} `{}`", i, c.name);
    check_prov_id(c.prov, what);
    if (c.name.empty()) fail(c.prov, fmt::format("case #{} has no name", i));
    for (const MuscleSetting& ms : c.muscles) check_setting(c, ms, what);
    for (const PointLoad& pl : c.loads) {
      if (!node_ok(pl.node))
        fail(c.prov, fmt::format("{} loads node id {} out of range", what, pl.node.value));
      if (!finite(pl.force)) fail(c.prov, what + " has a non-finite point load");
    }
  }

  void check_setting(const LoadCase& c, const MuscleSetting& ms, const std::string& what) {
    if (!element_ok(ms.element)) {
      fail(c.prov, fmt::format("{} sets element id {} out of range", what, ms.element.value));
      return;
    }
    std::string name = m_.element(ms.element).name;
    if (ms.force && !std::isfinite(*ms.force))
      fail(c.prov, fmt::format("{} gives `{}` a non-finite force", what, name));
    if (ms.rest_length && !(std::isfinite(*ms.rest_length) && *ms.rest_length > 0))
      fail(c.prov, fmt::format("{} gives `{}` rest length {} mm", what, name, *ms.rest_length));
    if (ms.activation && !(*ms.activation >= 0 && *ms.activation <= 1))
      fail(c.prov,
           fmt::format("{} gives `{}` activation {} outside [0, 1]", what, name, *ms.activation));
  }

  // Name lookups (`--case`, reports, results) rely on unique names per namespace.
  template <class Range>
  void check_unique(const Range& items, std::string_view kind) {
    std::unordered_set<std::string_view> seen;
    for (const auto& item : items)
      if (!item.name.empty() && !seen.insert(item.name).second)
        fail(item.prov, fmt::format("two {}s are named `{}`", kind, item.name));
  }

  void check_names() {
    check_unique(m_.nodes, "node");
    check_unique(m_.elements, "element");
    check_unique(m_.surfaces, "surface");
    check_unique(m_.cases, "case");
  }

  void check_reports_params_variants() {
    for (ElementId r : m_.reports)
      if (!element_ok(r))
        fail(ProvId{}, fmt::format("report names element id {} out of range", r.value));
    for (const Param& p : m_.params) {
      check_prov_id(p.prov, fmt::format("param `{}`", p.name));
      if (!std::isfinite(p.value))
        fail(p.prov, fmt::format("param `{}` has a non-finite value", p.name));
    }
    for (const Variant& v : m_.variants) {
      check_prov_id(v.prov, fmt::format("variant `{}`", v.name));
      bool known = false;
      for (const auto& c : v.choices) known = known || c == v.chosen;
      if (!known)
        fail(v.prov, fmt::format("variant `{}` chose `{}`, which is not one of its choices", v.name,
                                 v.chosen));
    }
    for (const Submodel& s : m_.submodels)
      check_prov_id(s.prov, fmt::format("submodel `{}`", s.name));
  }

  void check_mirrors() {
    for (const Mirror& mi : m_.mirrors) {
      std::string what = fmt::format("mirror `{}`", mi.name);
      check_prov_id(mi.prov, what);
      if (!finite(mi.plane_point) || !unit(mi.plane_normal))
        fail(mi.prov, what + " has a bad plane");
      for (const auto& pair : mi.nodes)
        if (!node_ok(pair[0]) || !node_ok(pair[1]))
          fail(mi.prov, what + " pairs a node id out of range");
      for (const auto& pair : mi.elements)
        if (!element_ok(pair[0]) || !element_ok(pair[1]))
          fail(mi.prov, what + " pairs an element id out of range");
    }
  }

  const Model& m_;
  support::DiagnosticEngine& diags_;
  bool ok_ = true;
};

}  // namespace

bool verify(const Model& model, support::DiagnosticEngine& diags) {
  return Verifier(model, diags).run();
}

}  // namespace sinew::ir
