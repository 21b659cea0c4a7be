// runtime::CaseResult -> sinew::Result (plain values, names instead of ids), with the
// diagnostics the CLI would print for it.
#include <fmt/format.h>

#include <algorithm>

#include "engine/api_internal.hpp"
#include "engine/pipeline.hpp"
#include "runtime/arms.hpp"

namespace sinew {
namespace {

SolveReport report_of(const ir::Model& model, const runtime::SolveReport& r) {
  SolveReport out;
  out.status = std::string(runtime::to_string(r.status));
  out.solver = std::string(runtime::to_string(r.solver));
  out.strategy = r.strategy;
  out.iterations = r.iterations;
  out.residual = r.residual;
  out.checked_residual = r.checked_residual;
  out.checked = r.checked;
  if (r.worst_node.valid() && r.worst_node.index() < model.nodes.size())
    out.worst_node = model.node(r.worst_node).name;
  out.detail = r.detail;
  for (const runtime::Attempt& a : r.attempts)
    out.attempts.push_back({a.strategy, std::string(runtime::to_string(a.status)), a.iterations,
                            a.residual, a.detail});
  // relax has no strategy ladder: its one run is the strategy "relax" and the one attempt.
  if (r.solver == runtime::SolverKind::relax && out.strategy.empty() && out.attempts.empty()) {
    out.strategy = "relax";
    out.attempts.push_back({"relax", out.status, out.iterations, out.residual, out.detail});
  }
  return out;
}

template <class T>
const T& by_name(const std::vector<T>& items, const std::string& name, const char* what) {
  auto it = std::find_if(items.begin(), items.end(), [&](const T& x) { return x.name == name; });
  if (it == items.end()) throw Error(fmt::format("the result has no {} `{}`", what, name));
  return *it;
}

/// Moment arms and joint torques of a converged case (its loads found by the case's name).
void add_mechanics(const ir::Model& m, const runtime::CaseResult& result, Result& out) {
  std::optional<ir::CaseId> which;
  for (size_t i = 0; i < m.cases.size(); ++i)
    if (m.cases[i].name == result.name) which = ir::CaseId(static_cast<int32_t>(i));
  const runtime::JointMechanics jm = runtime::joint_mechanics(m, result, which);
  out.moment_arms.reserve(jm.moment_arms.size());
  out.joint_torques.reserve(jm.torques.size());
  for (const runtime::MomentArm& a : jm.moment_arms) {
    const runtime::JointAxis& ax = jm.joints[a.joint].axes[a.axis];
    out.moment_arms.push_back({m.element(a.element).name, m.node(jm.joints[a.joint].node).name,
                               ax.name, ax.axis, a.moment_arm});
  }
  for (const runtime::JointTorque& t : jm.torques) {
    const runtime::JointAxis& ax = jm.joints[t.joint].axes[t.axis];
    out.joint_torques.push_back(
        {m.node(jm.joints[t.joint].node).name, ax.name, ax.axis, t.torque, t.other});
  }
}

}  // namespace

Result to_result(const Model::Impl& model, const runtime::CaseResult& result,
                 const runtime::SolverOptions& options, bool joint_mechanics) {
  const ir::Model& m = model.ir;
  Result out;
  out.case_name = result.name;
  out.converged = result.report.converged();
  out.report = report_of(m, result.report);
  out.elements.reserve(result.elements.size());
  for (size_t e = 0; e < result.elements.size(); ++e) {
    const runtime::ElementResult& r = result.elements[e];
    out.elements.push_back({m.elements[e].name, std::string(ir::to_string(m.elements[e].kind)),
                            r.tension, r.length, r.rest_length, r.slack});
  }
  out.nodes.reserve(result.nodes.size());
  for (size_t i = 0; i < result.nodes.size(); ++i) {
    const runtime::NodeResult& r = result.nodes[i];
    out.nodes.push_back({m.nodes[i].name, r.position, r.reaction, r.contact});
  }
  if (joint_mechanics) add_mechanics(m, result, out);
  if (result.sensitivities) {
    out.sensitivities_note = result.sensitivities->note;
    for (const runtime::Sensitivity& x : result.sensitivities->rows)
      out.sensitivities.push_back({x.output, x.parameter, x.unit, x.derivative, x.elasticity,
                                   x.output_value, x.parameter_value, x.reason});
  }
  support::DiagnosticEngine diags(model.session->sources());
  engine::report_result(m, result, options, diags);
  out.diagnostics = snapshot(model.session, diags);
  return out;
}

double Result::tension(const std::string& name) const {
  return by_name(elements, name, "element").tension;
}
const NodeResult& Result::node(const std::string& name) const {
  return by_name(nodes, name, "node");
}
const ElementResult& Result::element(const std::string& name) const {
  return by_name(elements, name, "element");
}

}  // namespace sinew
