// Builds small ir::Models in C++ for lint tests, with a fake source text (one line per entity)
// so that every diagnostic has a real span to point at.
#pragma once
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "lint/lint.hpp"
#include "ir/model.hpp"
#include "support/diagnostics.hpp"

namespace sinew::lint::test {

class ModelBuilder {
 public:
  ir::Model m;

  /// A source line for an entity; `comment` is appended (e.g. a suppression).
  ir::ProvId line(const std::string& text, const std::string& comment = {}) {
    auto begin = static_cast<uint32_t>(text_.size());
    text_ += text;
    auto end = static_cast<uint32_t>(text_.size());
    if (!comment.empty()) text_ += " " + comment;
    text_ += "\n";
    m.provenance.push_back({support::Span{support::FileId{0}, begin, end}, {}});
    return ir::ProvId(static_cast<int32_t>(m.provenance.size() - 1));
  }

  ir::NodeId node(const std::string& name, ir::Vec3 x, ir::NodeKind kind = ir::NodeKind::free,
                  const std::string& comment = {}) {
    ir::Node n;
    n.name = name;
    n.kind = kind;
    n.position = x;
    n.prov = line(name + " = JOINT", comment);
    m.nodes.push_back(n);
    return ir::NodeId(static_cast<int32_t>(m.nodes.size() - 1));
  }
  ir::NodeId ground(const std::string& name, ir::Vec3 x) {
    return node(name, x, ir::NodeKind::grounded);
  }

  /// An element; rest length < 0 means "the distance along its path times 0.99" (taut-ish).
  ir::ElementId element(const std::string& name, ir::ElementKind kind, std::vector<ir::NodeId> path,
                        double rest = -1, double modulus = 1000, double radius = 0.5) {
    ir::Element e;
    e.name = name;
    e.kind = kind;
    e.path = path;
    if (rest < 0) {
      rest = 0;
      for (size_t i = 1; i < path.size(); ++i) rest += dist(path[i - 1], path[i]);
      rest *= kind == ir::ElementKind::bone ? 1.0 : 0.99;
    }
    e.rest_length = rest;
    e.modulus = modulus;
    e.radius = radius;
    e.law.kind = kind == ir::ElementKind::bone ? ir::LawKind::linear : ir::LawKind::tension_linear;
    e.law.ea = modulus * std::numbers::pi * radius * radius;
    e.prov = line(name + " = ELEMENT");
    m.elements.push_back(e);
    return ir::ElementId(static_cast<int32_t>(m.elements.size() - 1));
  }
  ir::ElementId tendon(const std::string& name, std::vector<ir::NodeId> path, double rest = -1) {
    return element(name, ir::ElementKind::tendon, std::move(path), rest);
  }
  ir::ElementId bone(const std::string& name, ir::NodeId a, ir::NodeId b) {
    return element(name, ir::ElementKind::bone, {a, b}, -1, 10000, 2);
  }

  ir::SurfaceId sphere(const std::string& name, ir::Vec3 c, double r) {
    ir::Surface s;
    s.name = name;
    s.center = c;
    s.radius = r;
    s.prov = line(name + " = SPHERE");
    m.surfaces.push_back(s);
    return ir::SurfaceId(static_cast<int32_t>(m.surfaces.size() - 1));
  }

  ir::LoadCase& load_case(const std::string& name) {
    ir::LoadCase c;
    c.name = name;
    c.prov = line("case " + name);
    m.cases.push_back(c);
    return m.cases.back();
  }
  void point_load(const std::string& case_name, ir::NodeId n, ir::Vec3 f) {
    for (auto& c : m.cases)
      if (c.name == case_name) c.loads.push_back({n, f});
  }

  double dist(ir::NodeId a, ir::NodeId b) const {
    const auto& p = m.node(a).position;
    const auto& q = m.node(b).position;
    return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                     (p[2] - q[2]) * (p[2] - q[2]));
  }

  /// Runs every lint over the model; the returned engine holds the diagnostics.
  struct Result {
    std::vector<support::Diagnostic> diags;
    size_t warnings = 0;
    size_t count(support::Code c, bool include_suppressed = false) const {
      size_t n = 0;
      for (const auto& d : diags) n += d.code == c && (include_suppressed || !d.suppressed);
      return n;
    }
    const support::Diagnostic* first(support::Code c) const {
      for (const auto& d : diags)
        if (d.code == c) return &d;
      return nullptr;
    }
    std::string codes() const {
      std::string s;
      for (const auto& d : diags)
        s += std::string(support::code_info(d.code).code) + " " + d.message + "\n";
      return s;
    }
  };
  Result lint(support::SeverityPolicy policy = {}) {
    support::SourceManager sm;
    sm.add("model.sinew", text_);
    support::DiagnosticEngine engine(sm);
    engine.set_policy(policy);
    lint::run(m, engine);
    return {engine.sorted(), engine.warning_count()};
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

/// Three grounded nodes in z = 0 and a free node above them held by three taut tendons and
/// loaded upwards: clean under every rule.
inline ModelBuilder tripod() {
  ModelBuilder b;
  auto g1 = b.ground("G1", {0, 0, 0});
  auto g2 = b.ground("G2", {10, 0, 0});
  auto g3 = b.ground("G3", {0, 10, 0});
  auto f = b.node("F", {3, 3, 5});
  b.tendon("T1", {g1, f});
  b.tendon("T2", {g2, f});
  b.tendon("T3", {g3, f});
  b.load_case("pull");
  b.point_load("pull", f, {0, 0, 10});
  return b;
}

}  // namespace sinew::lint::test
