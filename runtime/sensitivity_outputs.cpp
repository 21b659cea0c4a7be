#include "runtime/sensitivity_outputs.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "runtime/sensitivity.hpp"

namespace sinew::runtime {
namespace {

using Eigen::Index;
using Eigen::Vector3d;

Index col(size_t i) { return static_cast<Index>(i); }
constexpr const char* kAxis[] = {"x", "y", "z"};

/// The reaction at node i as collect_result reports it (solve.cpp, fill_nodes).
Vector3d reaction(const Model& m, const Workspace& ws, size_t i) {
  if (!m.is_primary[i]) return -ws.force.col(col(i));
  const Vector3d f = ws.primary_force.col(col(i));
  const uint8_t dof = m.dof_count[i];
  if (dof == 0) return -f;
  const auto b = m.basis[i].leftCols(dof);
  return -(f - b * (b.transpose() * f));
}

bool has_modulus(const ir::Element& e) {
  using K = ir::LawKind;
  const K k = e.law.kind;
  const bool law =
      k == K::linear || k == K::tension_linear || k == K::toe_linear || k == K::length_actuator;
  if (!law || !(e.modulus > 0) || !(e.radius > 0)) return false;
  // EA from E pi r^2 (packed.cpp uses law.ea when set: the frontend sets it to that product).
  const double ea = e.modulus * std::numbers::pi * e.radius * e.radius;
  return e.law.ea <= 0 || std::abs(e.law.ea - ea) <= 1e-12 * ea;
}

/// Linear inputs: a step of 1e-3 of the value (1 in its unit at 0) only has rounding error.
double linear_step(double value) { return 1e-3 * std::max(std::abs(value), 1.0); }

}  // namespace

std::vector<Output> sensitivity_outputs(const ir::Model& irm, const CaseResult& result) {
  std::vector<Output> out;
  for (size_t e = 0; e < irm.elements.size(); ++e)
    out.push_back({Output::Kind::tension, e, 0, "tension:" + irm.elements[e].name, "N"});
  for (size_t i = 0; i < irm.nodes.size(); ++i)
    for (int a = 0; a < 3; ++a)
      out.push_back({Output::Kind::position, i, a,
                     fmt::format("position:{}.{}", irm.nodes[i].name, kAxis[a]), "mm"});
  for (size_t i = 0; i < irm.nodes.size() && i < result.nodes.size(); ++i)
    if (result.nodes[i].reaction)
      for (int a = 0; a < 3; ++a)
        out.push_back({Output::Kind::reaction, i, a,
                       fmt::format("reaction:{}.{}", irm.nodes[i].name, kAxis[a]), "N"});
  return out;
}

void output_values(const ir::Model&, const Model& m, const Workspace& ws,
                   const std::vector<Output>& outputs, Eigen::VectorXd& y) {
  y.resize(col(outputs.size()));
  for (size_t o = 0; o < outputs.size(); ++o) {
    const Output& out = outputs[o];
    double v = 0;
    switch (out.kind) {
      case Output::Kind::tension:
        v = ws.tension[out.index];
        break;
      case Output::Kind::position:
        v = ws.x(out.axis, col(out.index));
        break;
      case Output::Kind::reaction:
        v = reaction(m, ws, out.index)[out.axis];
        break;
    }
    y[col(o)] = v;
  }
}

std::vector<SensitivityParameter> input_parameters(const ir::Model& irm, const Model& m) {
  std::vector<SensitivityParameter> out;
  for (size_t e = 0; e < m.elements(); ++e) {
    if (m.laws[e].kind != ir::LawKind::force_source) continue;
    const double f = m.laws[e].force;
    out.push_back(
        {"force:" + irm.elements[e].name, "N", f, linear_step(f), true, [e](double d, Model& pm) {
           pm.laws[e].force += d;
           return std::string();
         }});
  }
  for (size_t e = 0; e < m.elements(); ++e) {
    const ir::Element& el = irm.elements[e];
    if (!has_modulus(el)) continue;
    const double area = std::numbers::pi * el.radius * el.radius;
    // EA = E pi r^2 (packed.cpp), so the modulus enters the law through EA alone.
    out.push_back({"modulus:" + el.name, "N/mm^2", el.modulus, linear_step(el.modulus), true,
                   [e, area](double d, Model& pm) {
                     pm.laws[e].ea += d * area;
                     pm.nominal_ea[e] = pm.laws[e].ea;
                     return std::string();
                   }});
  }
  for (size_t i = 0; i < m.nodes(); ++i) {
    if (m.load.col(col(i)).isZero(0)) continue;
    for (int a = 0; a < 3; ++a) {
      const double v = m.load(a, col(i));
      out.push_back({fmt::format("load:{}.{}", irm.nodes[i].name, kAxis[a]), "N", v,
                     linear_step(m.load.col(col(i)).norm()), true, [i, a](double d, Model& pm) {
                       pm.load(a, col(i)) += d;
                       return std::string();
                     }});
    }
  }
  return out;
}

}  // namespace sinew::runtime
