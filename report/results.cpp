#include "report/results.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "report/arms.hpp"
#include "report/joints.hpp"
#include "report/sensitivity.hpp"
#include "report/table.hpp"
#include "support/json_writer.hpp"

namespace sinew::cli {
namespace {

std::string node_name(const ir::Model& m, ir::NodeId id) {
  return id.valid() && id.index() < m.nodes.size() ? m.node(id).name : std::string("?");
}

/// " by load continuation (the direct solve stopped: max_iterations)" when newton's first
/// strategy did not produce the result; empty otherwise.
std::string strategy_note(const runtime::SolveReport& r) {
  if (r.strategy.empty() || r.strategy == "newton" || r.attempts.empty()) return {};
  std::string failed;
  int relax_iterations = 0;
  for (const auto& a : r.attempts)
    if (a.strategy != r.strategy)
      failed += fmt::format("{}{} stopped: {}", failed.empty() ? "" : "; ", a.strategy,
                            status_name(a.status));
    else
      relax_iterations = a.relax_iterations;
  // relax+newton's count is newton's; relax's own iterations came first and are said too.
  const std::string relax =
      relax_iterations > 0 ? fmt::format(" after {} relax iterations", relax_iterations) : "";
  return fmt::format(" by {}{} ({})", r.strategy, relax, failed);
}

std::string iterations(int n) { return fmt::format("{} iteration{}", n, n == 1 ? "" : "s"); }

std::string case_heading(const ir::Model& m, const runtime::CaseResult& c) {
  const auto& r = c.report;
  if (r.converged())
    return fmt::format("case `{}` ({}): converged in {}{}, residual {:.3g} N\n", c.name,
                       solver_name(r.solver), iterations(r.iterations), strategy_note(r),
                       r.residual);
  const std::string residual = r.status == runtime::Status::non_finite
                                   ? std::string("a non-finite value")
                                   : fmt::format("residual {:.3g} N", r.residual);
  return fmt::format(
      "case `{}` ({}): NOT solved ({}) after {}, {} at node `{}`; no "
      "results\n",
      c.name, solver_name(r.solver), status_name(r.status), iterations(r.iterations), residual,
      node_name(m, r.worst_node));
}

std::string element_table(const ir::Model& m, const runtime::CaseResult& c) {
  Table t({"element", "kind", "tension (N)", "length (mm)", "rest length (mm)", "slack"},
          {false, false, true, true, true, false});
  for (ir::ElementId id : reported_elements(m)) {
    const auto& e = m.element(id);
    const auto& r = c.elements.at(id.index());
    t.add({e.name, std::string(ir::to_string(e.kind)), fixed(r.tension), fixed(r.length),
           fixed(r.rest_length), r.slack ? "slack" : ""});
  }
  return t.str();
}

std::string node_table(const ir::Model& m, const runtime::CaseResult& c) {
  Table t({"node", "kind", "x (mm)", "y (mm)", "z (mm)", "Rx (N)", "Ry (N)", "Rz (N)"},
          {false, false, true, true, true, true, true, true});
  for (size_t i = 0; i < m.nodes.size() && i < c.nodes.size(); ++i) {
    const auto& n = c.nodes[i];
    std::vector<std::string> row = {m.nodes[i].name, std::string(ir::to_string(m.nodes[i].kind)),
                                    fixed(n.position[0]), fixed(n.position[1]),
                                    fixed(n.position[2])};
    for (int k = 0; k < 3; ++k)
      row.push_back(n.reaction ? fixed((*n.reaction)[static_cast<size_t>(k)]) : "");
    t.add(std::move(row));
  }
  return t.str();
}

std::string joint_table(const ir::Model& m, const runtime::CaseResult& c) {
  const std::vector<JointAngle> joints = joint_angles(m, c);
  if (joints.empty()) return {};
  Table t({"joint", "bones", "flexion (deg)", "start (deg)", "change (deg)"},
          {false, false, true, true, true});
  for (const auto& j : joints)
    t.add({m.node(j.node).name, m.element(j.proximal).name + "-" + m.element(j.distal).name,
           fixed(j.angle_deg), fixed(j.start_deg), fixed(j.angle_deg - j.start_deg)});
  return '\n' + t.str();
}

// Each surface's support force on the strands and nodes at it, and what wraps over it.
std::string surface_table(const ir::Model& m, const runtime::CaseResult& c) {
  if (m.surfaces.empty() || c.surfaces.size() < m.surfaces.size()) return {};
  Table t({"surface", "kind", "Rx (N)", "Ry (N)", "Rz (N)", "|R| (N)", "wrapped by (deg)"},
          {false, false, true, true, true, true, false});
  for (size_t s = 0; s < m.surfaces.size(); ++s) {
    const ir::Vec3& r = c.surfaces[s].reaction;
    std::string wraps;
    for (const auto& w : c.wraps)
      if (w.surface.index() == s && w.in_contact && w.element.index() < m.elements.size())
        wraps += fmt::format("{}{} {:.1f}", wraps.empty() ? "" : ", ", m.element(w.element).name,
                             w.wrap_angle * 180 / 3.14159265358979323846);
    t.add({m.surfaces[s].name, std::string(ir::to_string(m.surfaces[s].kind)), fixed(r[0]),
           fixed(r[1]), fixed(r[2]), fixed(std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2])),
           wraps});
  }
  return '\n' + t.str();
}

// Nodes pressed on a surface they may not enter, with the force the surface applies.
std::string contact_table(const ir::Model& m, const runtime::CaseResult& c) {
  Table t({"contact", "surfaces", "Fx (N)", "Fy (N)", "Fz (N)"}, {false, false, true, true, true});
  bool any = false;
  for (size_t i = 0; i < m.nodes.size() && i < c.nodes.size(); ++i) {
    if (!c.nodes[i].contact || m.nodes[i].contacts.empty()) continue;
    const ir::Vec3& f = *c.nodes[i].contact;
    if (std::abs(f[0]) + std::abs(f[1]) + std::abs(f[2]) < 0.0005) continue;  // lifted off
    std::string names;
    for (ir::SurfaceId sid : m.nodes[i].contacts)
      if (sid.index() < m.surfaces.size())
        names += (names.empty() ? "" : ", ") + m.surfaces[sid.index()].name;
    t.add({m.nodes[i].name, names, fixed(f[0]), fixed(f[1]), fixed(f[2])});
    any = true;
  }
  return any ? '\n' + t.str() : std::string();
}

void json_vec(support::JsonWriter& w, std::string_view key, const ir::Vec3& v) {
  w.key(key).begin_array().value(v[0]).value(v[1]).value(v[2]).end_array();
}

void json_elements(support::JsonWriter& w, const ir::Model& m, const runtime::CaseResult& c) {
  w.key("elements").begin_array();
  for (ir::ElementId id : reported_elements(m)) {
    const auto& r = c.elements.at(id.index());
    w.begin_object()
        .field("name", m.element(id).name)
        .field("kind", ir::to_string(m.element(id).kind))
        .field("tension_N", r.tension)
        .field("length_mm", r.length)
        .field("rest_length_mm", r.rest_length)
        .field("slack", r.slack)
        .end_object();
  }
  w.end_array();
}

void json_nodes(support::JsonWriter& w, const ir::Model& m, const runtime::CaseResult& c) {
  w.key("nodes").begin_array();
  for (size_t i = 0; i < m.nodes.size() && i < c.nodes.size(); ++i) {
    const auto& n = c.nodes[i];
    w.begin_object().field("name", m.nodes[i].name).field("kind", ir::to_string(m.nodes[i].kind));
    json_vec(w, "position_mm", n.position);
    if (n.reaction)
      json_vec(w, "reaction_N", *n.reaction);
    else
      w.key("reaction_N").null();
    w.end_object();
  }
  w.end_array();
}

void json_joints(support::JsonWriter& w, const ir::Model& m, const runtime::CaseResult& c) {
  w.key("joints").begin_array();
  for (const auto& j : joint_angles(m, c)) {
    w.begin_object().field("name", m.node(j.node).name);
    w.key("bones").begin_array().value(m.element(j.proximal).name).value(m.element(j.distal).name);
    w.end_array()
        .field("flexion_deg", j.angle_deg)
        .field("start_flexion_deg", j.start_deg)
        .field("change_deg", j.angle_deg - j.start_deg);
    // The joint's reaction: the support force at its node (held in forces mode), or null.
    const auto& reaction = j.node.index() < c.nodes.size() ? c.nodes[j.node.index()].reaction
                                                           : std::optional<ir::Vec3>();
    if (reaction)
      json_vec(w, "reaction_N", *reaction);
    else
      w.key("reaction_N").null();
    w.end_object();
  }
  w.end_array();
}

void json_contact(support::JsonWriter& w, const ir::Model& m, const runtime::CaseResult& c) {
  w.key("wraps").begin_array();
  for (const auto& wr : c.wraps) {
    w.begin_object()
        .field("element", m.element(wr.element).name)
        .field("segment", wr.segment)
        .field("surface", m.surface(wr.surface).name)
        .field("in_contact", wr.in_contact)
        .field("wrap_angle_rad", wr.wrap_angle);
    json_vec(w, "tangent_in_mm", wr.tangent_in);
    json_vec(w, "tangent_out_mm", wr.tangent_out);
    w.end_object();
  }
  w.end_array().key("surfaces").begin_array();
  for (size_t i = 0; i < m.surfaces.size() && i < c.surfaces.size(); ++i) {
    w.begin_object().field("name", m.surfaces[i].name);
    json_vec(w, "reaction_N", c.surfaces[i].reaction);
    w.end_object();
  }
  w.end_array();
}

// newton's strategies: which one produced the result and every one tried.
void json_attempts(support::JsonWriter& w, const runtime::SolveReport& r) {
  w.field("strategy", r.strategy).key("attempts").begin_array();
  for (const auto& a : r.attempts) {
    w.begin_object()
        .field("strategy", a.strategy)
        .field("status", status_name(a.status))
        .field("iterations", a.iterations)
        .field("relax_iterations", a.relax_iterations)
        .field("residual_N", a.residual)
        .field("detail", a.detail);
    w.end_object();
  }
  w.end_array();
}

void json_case(support::JsonWriter& w, const ir::Model& m, const runtime::CaseResult& c) {
  const auto& r = c.report;
  w.begin_object()
      .field("name", c.name)
      .field("solver", solver_name(r.solver))
      .field("converged", r.converged())
      .field("status", status_name(r.status))
      .field("iterations", r.iterations)
      .field("residual_N", r.residual)
      .field("checked_residual_N", r.checked_residual);
  if (r.solver == runtime::SolverKind::newton) json_attempts(w, r);
  if (r.converged()) {
    json_elements(w, m, c);
    json_nodes(w, m, c);
    json_joints(w, m, c);
    json_contact(w, m, c);
    json_mechanics(w, m, case_mechanics(m, c));
  } else {
    w.field("worst_node", node_name(m, r.worst_node));
    w.key("elements").begin_array().end_array().key("nodes").begin_array().end_array();
    w.key("moment_arms").begin_array().end_array().key("joint_torques").begin_array().end_array();
  }
  if (c.sensitivities) json_sensitivities(w, *c.sensitivities);
  w.end_object();
}

}  // namespace

std::string_view solver_name(runtime::SolverKind k) {
  return k == runtime::SolverKind::relax ? "relax" : "newton";
}

std::string_view status_name(runtime::Status s) {
  switch (s) {
    case runtime::Status::converged:
      return "converged";
    case runtime::Status::max_iterations:
      return "max_iterations";
    case runtime::Status::diverged:
      return "diverged";
    case runtime::Status::mechanism:
      return "mechanism";
    case runtime::Status::non_finite:
      return "non_finite";
    case runtime::Status::unverified:
      return "unverified";
    case runtime::Status::unstable:
      return "unstable";
  }
  return "unknown";
}

std::vector<ir::ElementId> reported_elements(const ir::Model& model) {
  if (!model.reports.empty()) return model.reports;
  std::vector<ir::ElementId> all;
  for (size_t i = 0; i < model.elements.size(); ++i) all.emplace_back(static_cast<int32_t>(i));
  return all;
}

std::string render_table(const ir::Model& model, const std::vector<runtime::CaseResult>& cases) {
  std::string out;
  for (size_t i = 0; i < cases.size(); ++i) {
    if (i) out += '\n';
    out += case_heading(model, cases[i]);
    if (!cases[i].report.converged()) continue;
    out += '\n' + element_table(model, cases[i]) + '\n' + node_table(model, cases[i]) +
           contact_table(model, cases[i]) + surface_table(model, cases[i]) +
           joint_table(model, cases[i]) + mechanics_tables(model, case_mechanics(model, cases[i]));
    if (cases[i].sensitivities) out += sensitivity_table(*cases[i].sensitivities);
  }
  return out;
}

std::string render_csv(const ir::Model& model, const std::vector<runtime::CaseResult>& cases) {
  std::string out = "case,solver,element,kind,tension_N,length_mm,rest_length_mm,slack\n";
  for (const auto& c : cases) {
    if (!c.report.converged()) continue;
    for (ir::ElementId id : reported_elements(model)) {
      const auto& e = model.element(id);
      const auto& r = c.elements.at(id.index());
      out += fmt::format("{},{},{},{},{},{},{},{}\n", csv_text(c.name),
                         solver_name(c.report.solver), csv_text(e.name), ir::to_string(e.kind),
                         csv_num(r.tension), csv_num(r.length), csv_num(r.rest_length), r.slack);
    }
  }
  return out;
}

std::string render_json(const ir::Model& model, const std::vector<runtime::CaseResult>& cases) {
  support::JsonWriter w;
  w.begin_object().field("sinew_result_version", kResultJsonVersion).field("model", model.source);
  w.key("cases").begin_array();
  for (const auto& c : cases) json_case(w, model, c);
  w.end_array().end_object();
  return w.take() + '\n';
}

}  // namespace sinew::cli
