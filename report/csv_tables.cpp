#include "report/csv_tables.hpp"

#include <fmt/format.h>

#include "report/arms.hpp"
#include "report/joints.hpp"
#include "report/results.hpp"
#include "report/table.hpp"

namespace sinew::cli {
namespace {

using Rows = std::vector<std::vector<Cell>>;

void add3(std::vector<Cell>& row, const std::optional<ir::Vec3>& v) {
  for (int k = 0; k < 3; ++k) row.emplace_back(v ? Cell((*v)[k]) : Cell());
}

Rows elements(const ir::Model& m, const runtime::CaseResult& c) {
  Rows out;
  for (ir::ElementId id : reported_elements(m)) {
    const auto& r = c.elements.at(id.index());
    out.push_back({m.element(id).name, std::string(ir::to_string(m.element(id).kind)), r.tension,
                   r.length, r.rest_length, r.slack});
  }
  return out;
}

Rows nodes(const ir::Model& m, const runtime::CaseResult& c) {
  Rows out;
  for (size_t i = 0; i < m.nodes.size() && i < c.nodes.size(); ++i) {
    const auto& n = c.nodes[i];
    std::vector<Cell> row{m.nodes[i].name, std::string(ir::to_string(m.nodes[i].kind))};
    add3(row, n.position);
    add3(row, n.reaction);
    add3(row, n.contact);
    out.push_back(std::move(row));
  }
  return out;
}

Rows joints(const ir::Model& m, const runtime::CaseResult& c) {
  Rows out;
  for (const auto& j : joint_angles(m, c)) {
    std::vector<Cell> row{
        m.node(j.node).name, m.element(j.proximal).name, m.element(j.distal).name, j.angle_deg,
        j.start_deg,         j.angle_deg - j.start_deg};
    // The joint's reaction, as in the JSON: the support force at its node, if held.
    add3(row, j.node.index() < c.nodes.size() ? c.nodes[j.node.index()].reaction
                                              : std::optional<ir::Vec3>());
    out.push_back(std::move(row));
  }
  return out;
}

Rows arms(const ir::Model& m, const runtime::CaseResult& c) {
  const runtime::JointMechanics jm = case_mechanics(m, c);
  Rows out;
  for (const auto& a : jm.moment_arms) {
    const auto& ax = jm.joints[a.joint].axes[a.axis];
    std::vector<Cell> row{m.element(a.element).name, m.node(jm.joints[a.joint].node).name,
                          std::string(ax.name)};
    add3(row, ax.axis);
    row.emplace_back(a.moment_arm);
    out.push_back(std::move(row));
  }
  return out;
}

Rows torques(const ir::Model& m, const runtime::CaseResult& c) {
  const runtime::JointMechanics jm = case_mechanics(m, c);
  Rows out;
  for (const auto& t : jm.torques) {
    const auto& ax = jm.joints[t.joint].axes[t.axis];
    std::vector<Cell> row{m.node(jm.joints[t.joint].node).name, std::string(ax.name)};
    add3(row, ax.axis);
    row.insert(row.end(), {t.torque, t.other, t.torque + t.other});
    out.push_back(std::move(row));
  }
  return out;
}

Rows wraps(const ir::Model& m, const runtime::CaseResult& c) {
  Rows out;
  for (const auto& w : c.wraps) {
    std::vector<Cell> row{m.element(w.element).name, static_cast<long long>(w.segment),
                          m.surface(w.surface).name, w.in_contact, w.wrap_angle};
    add3(row, w.tangent_in);
    add3(row, w.tangent_out);
    out.push_back(std::move(row));
  }
  return out;
}

struct Kind {
  std::string_view name, header;
  Rows (*rows)(const ir::Model&, const runtime::CaseResult&);
};

const Kind kKinds[] = {
    {"elements", "element,kind,tension_N,length_mm,rest_length_mm,slack", elements},
    {"nodes",
     "node,kind,x_mm,y_mm,z_mm,reaction_x_N,reaction_y_N,reaction_z_N,contact_x_N,"
     "contact_y_N,contact_z_N",
     nodes},
    {"joints",
     "joint,proximal,distal,flexion_deg,start_flexion_deg,change_deg,reaction_x_N,reaction_y_N,"
     "reaction_z_N",
     joints},
    {"moment_arms", "element,joint,axis_name,axis_x,axis_y,axis_z,moment_arm_mm", arms},
    {"joint_torques",
     "joint,axis_name,axis_x,axis_y,axis_z,torque_Nmm,other_torque_Nmm,balance_Nmm", torques},
    {"wraps",
     "element,segment,surface,in_contact,wrap_angle_rad,tangent_in_x_mm,tangent_in_y_mm,"
     "tangent_in_z_mm,tangent_out_x_mm,tangent_out_y_mm,tangent_out_z_mm",
     wraps},
};

const Kind* kind_of(std::string_view name) {
  for (const Kind& k : kKinds)
    if (k.name == name) return &k;
  return nullptr;
}

}  // namespace

std::string csv_cell(const Cell& cell) {
  struct Visit {
    std::string operator()(std::monostate) const { return {}; }
    std::string operator()(double v) const { return csv_num(v); }
    std::string operator()(long long v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& s) const { return csv_text(s); }
  };
  return std::visit(Visit{}, cell);
}

const std::vector<std::string>& csv_table_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Kind& k : kKinds) out.emplace_back(k.name);
    return out;
  }();
  return names;
}

std::string_view csv_table_columns(std::string_view name) {
  const Kind* k = kind_of(name);
  return k ? k->header : std::string_view();
}

std::vector<std::vector<Cell>> csv_table_rows(const ir::Model& model, const runtime::CaseResult& c,
                                              std::string_view name) {
  const Kind* k = kind_of(name);
  return k ? k->rows(model, c) : Rows{};
}

std::string render_csv_table(const ir::Model& model, const std::vector<runtime::CaseResult>& cases,
                             std::string_view name) {
  const Kind* k = kind_of(name);
  if (!k || k->name == "elements") return render_csv(model, cases);  // byte for byte as before
  std::string out = fmt::format("case,solver,{}\n", k->header);
  for (const auto& c : cases) {
    if (!c.report.converged()) continue;
    const std::string prefix =
        csv_text(c.name) + "," + std::string(solver_name(c.report.solver)) + ",";
    for (const auto& row : k->rows(model, c)) {
      out += prefix;
      for (size_t i = 0; i < row.size(); ++i) out += (i ? "," : "") + csv_cell(row[i]);
      out += '\n';
    }
  }
  return out;
}

}  // namespace sinew::cli
