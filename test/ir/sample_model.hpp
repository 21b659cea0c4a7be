// A small valid IR built by hand (no frontend): two grounded nodes, a free junction, a bone
// with an insertion, a wrapped tendon, one case. Tests break one invariant at a time.
#pragma once
#include "ir/model.hpp"
#include "support/source.hpp"

namespace sinew::test {

inline ir::Model sample_model(support::SourceManager& sm) {
  using namespace sinew::ir;
  support::FileId f = sm.add("m.sinew", "A = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1\n");
  Model m;
  m.source = "m.sinew";
  m.provenance.push_back({support::Span{f, 0, 1}, {}});
  m.provenance.push_back({support::Span{f, 28, 29}, {}});
  m.provenance.back().frames.push_back({"loop `i = 3`", support::Span{f, 30, 31}});
  auto node = [&](std::string name, NodeKind k, Vec3 p) {
    Node n;
    n.name = std::move(name);
    n.kind = k;
    n.position = p;
    n.radius = 1;
    n.prov = ProvId(0);
    m.nodes.push_back(n);
  };
  node("A", NodeKind::grounded, {0, 0, 0});
  node("B", NodeKind::free, {10, 0, 0});
  node("C", NodeKind::grounded, {20, 0, 0});
  node("I", NodeKind::insertion, {5, 0, 0});
  m.nodes[3].bone = ElementId(0);
  m.nodes[3].t = 0.5;
  m.nodes[1].prov = ProvId(1);
  auto element = [&](std::string name, ElementKind k, NodeId a, NodeId b, LawKind law) {
    Element e;
    e.name = std::move(name);
    e.kind = k;
    e.path = {a, b};
    e.rest_length = 10;
    e.modulus = 1000;
    e.radius = 0.5;
    e.law.kind = law;
    e.law.ea = 785.398;
    e.prov = ProvId(0);
    m.elements.push_back(e);
  };
  element("AC", ElementKind::bone, NodeId(0), NodeId(2), LawKind::linear);
  element("AB", ElementKind::tendon, NodeId(0), NodeId(1), LawKind::tension_linear);
  element("M", ElementKind::muscle, NodeId(1), NodeId(2), LawKind::length_actuator);
  Surface s;
  s.name = "S";
  s.center = {5, 1, 0};
  s.radius = 0.5;
  s.prov = ProvId(0);
  m.surfaces.push_back(s);
  m.elements[1].wraps.push_back({0, SurfaceId(0), 1});
  LoadCase c;
  c.name = "I";
  c.muscles.push_back({ElementId(2), 25.0, std::nullopt, std::nullopt});
  c.loads.push_back({NodeId(1), {0, -1, 0}});
  c.prov = ProvId(0);
  m.cases.push_back(c);
  m.reports.push_back(ElementId(1));
  m.params.push_back({"n", 3, "mm", ProvId(0)});
  m.variants.push_back({"topo", {"a", "b"}, "a", ProvId(0)});
  return m;
}

}  // namespace sinew::test
