// Small helpers to build IR models in C++ for the runtime tests (no frontend needed).
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "ir/model.hpp"
#include "runtime/solve.hpp"

namespace sinew::test {

inline double norm(const ir::Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
inline ir::Vec3 sub(const ir::Vec3& a, const ir::Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline double dist(const ir::Vec3& a, const ir::Vec3& b) { return norm(sub(a, b)); }

/// Every node's position as the model has it (mm), in node order.
inline std::vector<ir::Vec3> start_positions(const ir::Model& m) {
  std::vector<ir::Vec3> x;
  for (const auto& n : m.nodes) x.push_back(n.position);
  return x;
}

struct Builder {
  ir::Model m;

  ir::NodeId node(std::string name, ir::Vec3 at, ir::NodeKind kind = ir::NodeKind::free) {
    ir::Node n;
    n.name = std::move(name);
    n.position = at;
    n.kind = kind;
    m.nodes.push_back(std::move(n));
    return ir::NodeId(static_cast<int32_t>(m.nodes.size() - 1));
  }
  ir::NodeId ground(std::string name, ir::Vec3 at) {
    return node(std::move(name), at, ir::NodeKind::grounded);
  }

  /// An element along `path` with law `kind`, EA (N) and rest length L0 (mm; <= 0: the
  /// path's start length).
  ir::ElementId element(std::string name, std::vector<ir::NodeId> path, ir::LawKind kind, double ea,
                        double rest = 0, ir::ElementKind ek = ir::ElementKind::tendon) {
    ir::Element e;
    e.name = std::move(name);
    e.kind = ek;
    e.path = std::move(path);
    double l = 0;
    for (size_t i = 0; i + 1 < e.path.size(); ++i)
      l += dist(m.node(e.path[i]).position, m.node(e.path[i + 1]).position);
    e.rest_length = rest > 0 ? rest : l;
    e.law.kind = kind;
    e.law.ea = ea;
    e.radius = 0.5;
    m.elements.push_back(std::move(e));
    return ir::ElementId(static_cast<int32_t>(m.elements.size() - 1));
  }
  ir::ElementId tendon(std::string name, std::vector<ir::NodeId> path, double ea = 785,
                       double rest = 0) {
    return element(std::move(name), std::move(path), ir::LawKind::tension_linear, ea, rest);
  }
  ir::ElementId bone(std::string name, ir::NodeId a, ir::NodeId b, double ea = 1e6) {
    return element(std::move(name), {a, b}, ir::LawKind::linear, ea, 0, ir::ElementKind::bone);
  }
  ir::ElementId force_muscle(std::string name, ir::NodeId a, ir::NodeId b, double force) {
    auto id =
        element(std::move(name), {a, b}, ir::LawKind::force_source, 0, 0, ir::ElementKind::muscle);
    m.elements.back().law.params = {force};
    return id;
  }
  ir::SurfaceId surface(ir::SurfaceKind kind, ir::Vec3 center, double radius,
                        ir::Vec3 axis = {0, 0, 1}) {
    ir::Surface s;
    s.name = "S" + std::to_string(m.surfaces.size());
    s.kind = kind;
    s.center = center;
    s.radius = radius;
    s.axis = axis;
    m.surfaces.push_back(std::move(s));
    return ir::SurfaceId(static_cast<int32_t>(m.surfaces.size() - 1));
  }
  /// The model's first case (created on demand); loads and muscle settings go there.
  ir::LoadCase& the_case() {
    if (m.cases.empty()) {
      m.cases.emplace_back();
      m.cases.back().name = "case";
    }
    return m.cases.front();
  }
  void load(ir::NodeId n, ir::Vec3 f) { the_case().loads.push_back({n, f}); }
  ir::MuscleSetting& setting(ir::ElementId e) {
    the_case().muscles.emplace_back();
    the_case().muscles.back().element = e;
    return the_case().muscles.back();
  }
};

inline runtime::CaseResult solve(const ir::Model& m, runtime::SolverKind kind,
                                 runtime::SolverOptions o = {}) {
  o.solver = kind;
  return runtime::solve_case(
      m, m.cases.empty() ? std::nullopt : std::optional<ir::CaseId>(ir::CaseId(0)), o);
}

}  // namespace sinew::test
