// The implicit function theorem at a solved equilibrium (sensitivity.hpp says what and why).
#include "runtime/sensitivity.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "runtime/kept.hpp"
#include "runtime/sensitivity_outputs.hpp"
#include "runtime/state.hpp"

namespace sinew::runtime {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

Index col(size_t i) { return static_cast<Index>(i); }

/// The residual r(z, p) and the outputs y(z, p) of a (perturbed) model at z = (q, N): the
/// coordinates and each active contact's normal force, a free unknown (the surface pushes
/// along its normal; a hinge or slider takes what is off its plane or line). r is the
/// generalized force, then each active contact's gap scaled to a force.
struct Evaluator {
  const ir::Model& ir_model;
  const std::vector<Output>& outputs;
  std::vector<size_t> active;  ///< the active contacts, in z's order after q
  double gap_scale = 1;        ///< N/mm: makes a gap row commensurate with the force rows
  Workspace ws;

  void operator()(const Model& m, const VectorXd& z, VectorXd& r, VectorXd& y) {
    const Index n = m.dof;
    ws.q = z.head(n);
    for (size_t k = 0; k < active.size(); ++k) ws.contact_given[active[k]] = z[n + col(k)];
    evaluate(m, ws, false);
    r.resize(z.size());
    r.head(n) = ws.gen_force;
    for (size_t k = 0; k < active.size(); ++k)
      r[n + col(k)] = gap_scale * contact_gap(m, ws, active[k]);
    output_values(ir_model, m, ws, outputs, y);
  }

  /// Which tension-only strands pull at the last evaluation (the slack side of the switch).
  std::vector<uint8_t> taut(const Model& m) const {
    std::vector<uint8_t> out(m.elements(), 1);
    for (size_t e = 0; e < m.elements(); ++e) out[e] = m.compresses[e] || ws.tension[e] > 0;
    return out;
  }
};

/// The first element whose slack state differs from `center`'s, or -1.
int32_t switched(const std::vector<uint8_t>& center, const std::vector<uint8_t>& now) {
  for (size_t e = 0; e < center.size(); ++e)
    if (center[e] != now[e]) return static_cast<int32_t>(e);
  return -1;
}

VectorXd equilibrium_q(const Model& m, const CaseResult& result) {
  VectorXd q = VectorXd::Zero(m.dof);
  for (size_t i = 0; i < m.nodes(); ++i) {
    if (m.dof_offset[i] < 0 || !m.is_primary[i]) continue;
    const auto& p = result.nodes[i].position;
    const Vector3d d = Vector3d(p[0], p[1], p[2]) - m.start.col(col(i));
    for (uint8_t j = 0; j < m.dof_count[i]; ++j) q[m.dof_offset[i] + j] = m.basis[i].col(j).dot(d);
  }
  return q;
}

/// Holds the equilibrium's active set, each active contact's normal force an unknown (its
/// value at the equilibrium appended to z); a reason when the derivative does not exist there
/// (a contact at zero force, or touching without pressing).
std::string fix_contacts(const ir::Model& irm, const Model& m, Evaluator& ev, VectorXd& z,
                         double step) {
  Workspace& ws = ev.ws;
  ws.contact_hold.clear();
  ws.contact_given.clear();
  evaluate(m, ws, false);
  ws.contact_hold = ws.contact_active;
  ws.contact_given = ws.contact_force;
  double scale = 1;
  for (size_t e = 0; e < m.elements(); ++e)
    scale = std::max(scale, std::max(ws.tangent[e], 0.0) +
                                (ws.length[e] > 0 ? std::abs(ws.tension[e]) / ws.length[e] : 0));
  ev.gap_scale = scale;
  std::vector<double> forces;
  for (size_t c = 0; c < m.contacts.size(); ++c) {
    const auto node = static_cast<size_t>(m.contacts[c].node);
    const std::string& name = irm.nodes[node].name;
    const std::string& surface = irm.surfaces[static_cast<size_t>(m.contacts[c].surface)].name;
    if (!ws.contact_active[c]) {
      if (m.dof_count[node] > 0 && m.is_primary[node] && contact_gap(m, ws, c) < 4 * step)
        return fmt::format(
            "node `{}` touches `{}` without pressing on it: a contact switch, "
            "where the derivatives are one-sided",
            name, surface);
      continue;
    }
    if (ws.contact_force[c] <= 1e-9 * scale)
      return fmt::format(
          "node `{}` presses on `{}` with ~0 N: a contact switch, where the "
          "derivatives are one-sided",
          name, surface);
    ev.active.push_back(c);
    forces.push_back(ws.contact_force[c]);
  }
  const Index n = z.size();
  z.conservativeResize(n + col(forces.size()));
  for (size_t k = 0; k < forces.size(); ++k) z[n + col(k)] = forces[k];
  return {};
}

std::string unit_of(const std::string& out_unit, const std::string& param_unit) {
  return param_unit.empty() ? out_unit : out_unit + "/" + param_unit;
}

/// Per output, the size below which its value is rounding (1e-9 of the largest value of its
/// kind: a held bone's ~1e-10 N): no elasticity of that.
VectorXd rounding_of(const std::vector<Output>& outs, const VectorXd& y0) {
  double largest[3] = {0, 0, 0};
  for (size_t o = 0; o < outs.size(); ++o) {
    double& l = largest[static_cast<int>(outs[o].kind)];
    l = std::max(l, std::abs(y0[col(o)]));
  }
  VectorXd out(y0.size());
  for (size_t o = 0; o < outs.size(); ++o)
    out[col(o)] = 1e-9 * largest[static_cast<int>(outs[o].kind)];
  return out;
}

void add_rows(SensitivityReport& rep, const std::vector<Output>& outs, const VectorXd& y0,
              const SensitivityParameter& p, const VectorXd* dy, const std::string& reason) {
  const VectorXd rounding = rounding_of(outs, y0);
  for (size_t o = 0; o < outs.size(); ++o) {
    Sensitivity s;
    s.output = outs[o].name;
    s.parameter = p.name;
    s.unit = unit_of(outs[o].unit, p.unit);
    s.output_value = y0[col(o)];
    s.parameter_value = p.value;
    if (dy) {
      s.derivative = (*dy)[col(o)];
      if (p.value != 0 && std::abs(s.output_value) > rounding[col(o)])
        s.elasticity = *s.derivative * p.value / s.output_value;
    } else {
      s.reason = reason;
    }
    rep.rows.push_back(std::move(s));
  }
}

/// dr/dz and dy/dz (k, yz: sized), a column per coordinate (central, h mm) and per contact
/// force (forward: it enters linearly); a reason when a strand switches within a step.
std::string jacobian(const ir::Model& irm, const Model& m, Evaluator& ev,
                     const std::vector<uint8_t>& taut0, const VectorXd& z0, const VectorXd& r0,
                     const VectorXd& y0, double h, MatrixXd& k, MatrixXd& yz) {
  VectorXd rp, rm, yp, ym;
  for (Index j = 0; j < z0.size(); ++j) {
    const bool linear = j >= m.dof;
    const double step = linear ? 1e-3 * std::max(1.0, std::abs(z0[j])) : h;
    VectorXd z = z0;
    z[j] += step;
    ev(m, z, rp, yp);
    int32_t e = switched(taut0, ev.taut(m));
    rm = r0;
    ym = y0;
    if (!linear) {
      z[j] = z0[j] - step;
      ev(m, z, rm, ym);
      if (e < 0) e = switched(taut0, ev.taut(m));
    }
    if (e >= 0)
      return fmt::format(
          "`{}` is at its slack length at the equilibrium: a switch, where the "
          "derivatives are one-sided",
          irm.elements[static_cast<size_t>(e)].name);
    const double span = linear ? step : 2 * step;
    k.col(j) = (rp - rm) / span;
    yz.col(j) = (yp - ym) / span;
  }
  return {};
}

/// dy/dp for parameter p into dy (pm: scratch for the perturbed model), or why not.
std::string derivative(const ir::Model& irm, const Model& m, Model& pm, Evaluator& ev,
                       const std::vector<uint8_t>& taut0, const SensitivityParameter& p,
                       const VectorXd& z0, const VectorXd& r0, const VectorXd& y0,
                       const Eigen::FullPivLU<MatrixXd>& lu, const MatrixXd& yz, VectorXd& dy) {
  VectorXd rp, rm = r0, yp, ym = y0;
  for (double sign : {1.0, -1.0}) {
    if (sign < 0 && p.linear) break;  // (r(p + h) - r(p)) / h is exact to rounding
    pm = m;
    std::string fail = p.perturb(sign * p.step, pm);
    if (fail.empty() && !same_structure(m, pm)) fail = "it changes the network's shape";
    if (!fail.empty()) return fail;
    ev(pm, z0, sign > 0 ? rp : rm, sign > 0 ? yp : ym);
    const int32_t e = switched(taut0, ev.taut(pm));
    if (e >= 0)
      return fmt::format("`{}` changes between slack and taut within the step",
                         irm.elements[static_cast<size_t>(e)].name);
  }
  const double span = p.linear ? p.step : 2 * p.step;
  dy = (yp - ym) / span;
  if (z0.size() > 0) dy -= yz * lu.solve((rp - rm) / span);
  return {};
}

}  // namespace

std::string sensitivity_precondition(const CaseResult& result) {
  const SolveReport& r = result.report;
  if (!r.converged()) return "the case did not converge: there is no equilibrium to differentiate";
  if (r.solver == SolverKind::relax)
    return "relax's equilibrium holds only to its threshold: sensitivities need newton's";
  if (!r.unloaded.empty())
    return "some nodes carry no force, so their positions (and the derivatives) are undetermined";
  return {};
}

SensitivityReport sensitivities(const ir::Model& irm, const Model& m, const CaseResult& result,
                                std::span<const SensitivityParameter> params) {
  SensitivityReport rep;
  rep.parameters = static_cast<int>(params.size());
  rep.note = sensitivity_precondition(result);
  if (!rep.note.empty()) return rep;  // no outputs to list either
  const std::vector<Output> outs = sensitivity_outputs(irm, result);
  rep.rows.reserve(outs.size() * params.size());
  Evaluator ev{irm, outs, {}, 1, {}};
  init_workspace(m, ev.ws);
  VectorXd z0 = equilibrium_q(m, result);
  ev.ws.q = z0;  // fix_contacts reads the active set and the contact forces there
  const double h = 1e-6 * std::max(1.0, m.start.cwiseAbs().maxCoeff());  // mm
  std::string why = fix_contacts(irm, m, ev, z0, h);
  VectorXd r0, y0;
  ev(m, z0, r0, y0);
  const std::vector<uint8_t> taut0 = ev.taut(m);
  // A result from other numbers than `m`'s (a caller's mistake) is no root of r: refused.
  const double force_scale = 1 + (y0.size() ? y0.cwiseAbs().maxCoeff() : 0.0);
  if (why.empty() && r0.size() && r0.cwiseAbs().maxCoeff() > 1e-6 * force_scale)
    why = fmt::format("the result is not an equilibrium of this model (residual {:.3g} N)",
                      r0.cwiseAbs().maxCoeff());
  const Index n = z0.size();
  MatrixXd k(n, n), yz(col(outs.size()), n);
  if (why.empty()) why = jacobian(irm, m, ev, taut0, z0, r0, y0, h, k, yz);
  Eigen::FullPivLU<MatrixXd> lu;
  if (why.empty() && n > 0) {
    lu.compute(k);
    if (!lu.isInvertible()) why = "the stiffness at the equilibrium is singular (a mechanism)";
  }
  if (!why.empty()) {
    rep.note = why;
    for (const auto& p : params) add_rows(rep, outs, y0, p, nullptr, why);
    return rep;
  }
  Model pm = m;
  VectorXd dy;
  for (const SensitivityParameter& p : params) {
    const std::string fail = derivative(irm, m, pm, ev, taut0, p, z0, r0, y0, lu, yz, dy);
    add_rows(rep, outs, y0, p, fail.empty() ? &dy : nullptr, fail);
  }
  return rep;
}

}  // namespace sinew::runtime
