#include "ir/json.hpp"

#include "support/json_writer.hpp"

namespace sinew::ir {
namespace {

using support::JsonWriter;

void vec(JsonWriter& w, std::string_view key, const Vec3& v) {
  w.key(key).begin_array();
  for (double x : v) w.value(x);
  w.end_array();
}

template <class IdT>
void opt_id(JsonWriter& w, std::string_view key, const std::optional<IdT>& id) {
  w.key(key);
  if (id)
    w.value(id->value);
  else
    w.null();
}

template <class T>
void opt_num(JsonWriter& w, std::string_view key, const std::optional<T>& v) {
  w.key(key);
  if (v)
    w.value(*v);
  else
    w.null();
}

void node(JsonWriter& w, const Node& n) {
  w.begin_object().field("name", n.name).field("kind", to_string(n.kind));
  vec(w, "position_mm", n.position);
  w.field("radius_mm", n.radius);
  vec(w, "axis", n.axis);
  vec(w, "flexion_axis", n.flexion);
  opt_id(w, "bone", n.bone);
  w.field("t", n.t).key("contacts").begin_array();
  for (SurfaceId s : n.contacts) w.value(s.value);
  w.end_array().field("prov", n.prov.value).end_object();
}

void law(JsonWriter& w, const Law& l) {
  w.key("law").begin_object().field("kind", to_string(l.kind)).field("ea_N", l.ea);
  w.key("params").begin_array();
  for (double p : l.params) w.value(p);
  w.end_array().key("points").begin_array();
  for (const auto& p : l.points) w.begin_array().value(p[0]).value(p[1]).end_array();
  w.end_array().field("constant_volume", l.constant_volume).end_object();
}

void element(JsonWriter& w, const Element& e) {
  w.begin_object().field("name", e.name).field("kind", to_string(e.kind)).key("path").begin_array();
  for (NodeId n : e.path) w.value(n.value);
  w.end_array()
      .field("rest_length_mm", e.rest_length)
      .field("modulus_N_per_mm2", e.modulus)
      .field("radius_mm", e.radius);
  law(w, e.law);
  w.key("wraps").begin_array();
  for (const Wrap& wr : e.wraps)
    w.begin_object()
        .field("segment", wr.segment)
        .field("surface", wr.surface.value)
        .field("side", int{wr.side})
        .end_object();
  w.end_array().field("prov", e.prov.value).end_object();
}

void surface(JsonWriter& w, const Surface& s) {
  w.begin_object().field("name", s.name).field("kind", to_string(s.kind));
  vec(w, "center_mm", s.center);
  vec(w, "axis", s.axis);
  w.field("radius_mm", s.radius);
  opt_id(w, "anchor_a", s.anchor_a);
  opt_id(w, "anchor_b", s.anchor_b);
  w.field("prov", s.prov.value).end_object();
}

void load_case(JsonWriter& w, const LoadCase& c) {
  w.begin_object()
      .field("name", c.name)
      .field("mode", to_string(c.mode))
      .key("muscles")
      .begin_array();
  for (const MuscleSetting& ms : c.muscles) {
    w.begin_object().field("element", ms.element.value);
    opt_num(w, "force_N", ms.force);
    opt_num(w, "rest_length_mm", ms.rest_length);
    opt_num(w, "activation", ms.activation);
    w.end_object();
  }
  w.end_array().key("loads").begin_array();
  for (const PointLoad& pl : c.loads) {
    w.begin_object().field("node", pl.node.value);
    vec(w, "force_N", pl.force);
    w.end_object();
  }
  w.end_array().field("prov", c.prov.value).end_object();
}

void span(JsonWriter& w, const support::Span& s, const support::SourceManager* sm) {
  w.begin_object()
      .field("file_id", s.file.value)
      .field("byte_start", s.begin)
      .field("byte_end", s.end);
  if (sm && s.valid() && static_cast<size_t>(s.file.value) < sm->size()) {
    const auto& f = sm->file(s.file);
    if (s.begin <= f.text().size()) {
      auto lc = f.line_col(s.begin);
      w.field("file", f.path()).field("line", lc.line).field("column", lc.column);
    }
  }
  w.end_object();
}

void provenance(JsonWriter& w, const Provenance& p, const support::SourceManager* sm) {
  w.begin_object().key("span");
  span(w, p.span, sm);
  w.key("frames").begin_array();
  for (const Frame& f : p.frames) {
    w.begin_object().field("what", f.what).key("span");
    span(w, f.span, sm);
    w.end_object();
  }
  w.end_array().end_object();
}

void named_extras(JsonWriter& w, const Model& m) {
  w.key("params").begin_array();
  for (const Param& p : m.params)
    w.begin_object()
        .field("name", p.name)
        .field("value", p.value)
        .field("unit", p.unit)
        .field("used", p.used)
        .field("prov", p.prov.value)
        .end_object();
  w.end_array().key("variants").begin_array();
  for (const Variant& v : m.variants) {
    w.begin_object().field("name", v.name).key("choices").begin_array();
    for (const auto& c : v.choices) w.value(c);
    w.end_array()
        .field("chosen", v.chosen)
        .field("used", v.used)
        .field("prov", v.prov.value)
        .end_object();
  }
  w.end_array().key("submodels").begin_array();
  for (const Submodel& s : m.submodels)
    w.begin_object()
        .field("name", s.name)
        .field("used", s.used)
        .field("prov", s.prov.value)
        .end_object();
  w.end_array();
}

void mirrors(JsonWriter& w, const Model& m) {
  w.key("mirrors").begin_array();
  for (const Mirror& mi : m.mirrors) {
    w.begin_object().field("name", mi.name);
    vec(w, "plane_point_mm", mi.plane_point);
    vec(w, "plane_normal", mi.plane_normal);
    w.key("nodes").begin_array();
    for (const auto& p : mi.nodes) w.begin_array().value(p[0].value).value(p[1].value).end_array();
    w.end_array().key("elements").begin_array();
    for (const auto& p : mi.elements)
      w.begin_array().value(p[0].value).value(p[1].value).end_array();
    w.end_array().field("prov", mi.prov.value).end_object();
  }
  w.end_array();
}

}  // namespace

std::string to_json(const Model& m, const support::SourceManager* sources) {
  JsonWriter w;
  w.begin_object().field("sinew_ir_version", kIrJsonVersion).field("source", m.source);
  w.key("nodes").begin_array();
  for (const Node& n : m.nodes) node(w, n);
  w.end_array().key("elements").begin_array();
  for (const Element& e : m.elements) element(w, e);
  w.end_array().key("surfaces").begin_array();
  for (const Surface& s : m.surfaces) surface(w, s);
  w.end_array().key("cases").begin_array();
  for (const LoadCase& c : m.cases) load_case(w, c);
  w.end_array().key("reports").begin_array();
  for (ElementId r : m.reports) w.value(r.value);
  w.end_array();
  named_extras(w, m);
  mirrors(w, m);
  w.key("provenance").begin_array();
  for (const Provenance& p : m.provenance) provenance(w, p, sources);
  w.end_array().end_object();
  std::string out = w.take();
  out += '\n';
  return out;
}

}  // namespace sinew::ir
