#include "report/csv_tables.hpp"

#include <fmt/format.h>

#include "report/arms.hpp"
#include "report/joints.hpp"
#include "report/results.hpp"
#include "report/table.hpp"

namespace sinew::cli {
namespace {

std::string prefix(const runtime::CaseResult& c) {
  return csv_text(c.name) + "," + std::string(solver_name(c.report.solver)) + ",";
}

std::string opt3(const std::optional<ir::Vec3>& v) {
  if (!v) return ",,";
  return fmt::format("{},{},{}", csv_num((*v)[0]), csv_num((*v)[1]), csv_num((*v)[2]));
}

std::string nodes(const ir::Model& m, const runtime::CaseResult& c) {
  std::string out;
  for (size_t i = 0; i < m.nodes.size() && i < c.nodes.size(); ++i) {
    const auto& n = c.nodes[i];
    out += fmt::format("{}{},{},{},{},{}\n", prefix(c), csv_text(m.nodes[i].name),
                       ir::to_string(m.nodes[i].kind), opt3(n.position), opt3(n.reaction),
                       opt3(n.contact));
  }
  return out;
}

std::string joints(const ir::Model& m, const runtime::CaseResult& c) {
  std::string out;
  for (const auto& j : joint_angles(m, c))
    out +=
        fmt::format("{}{},{},{},{},{},{}\n", prefix(c), csv_text(m.node(j.node).name),
                    csv_text(m.element(j.proximal).name), csv_text(m.element(j.distal).name),
                    csv_num(j.angle_deg), csv_num(j.start_deg), csv_num(j.angle_deg - j.start_deg));
  return out;
}

std::string arms(const ir::Model& m, const runtime::CaseResult& c) {
  const runtime::JointMechanics jm = case_mechanics(m, c);
  std::string out;
  for (const auto& a : jm.moment_arms) {
    const auto& ax = jm.joints[a.joint].axes[a.axis];
    out += fmt::format("{}{},{},{},{},{}\n", prefix(c), csv_text(m.element(a.element).name),
                       csv_text(m.node(jm.joints[a.joint].node).name), ax.name, opt3(ax.axis),
                       csv_num(a.moment_arm));
  }
  return out;
}

std::string torques(const ir::Model& m, const runtime::CaseResult& c) {
  const runtime::JointMechanics jm = case_mechanics(m, c);
  std::string out;
  for (const auto& t : jm.torques) {
    const auto& ax = jm.joints[t.joint].axes[t.axis];
    out += fmt::format("{}{},{},{},{},{},{}\n", prefix(c),
                       csv_text(m.node(jm.joints[t.joint].node).name), ax.name, opt3(ax.axis),
                       csv_num(t.torque), csv_num(t.other), csv_num(t.torque + t.other));
  }
  return out;
}

std::string wraps(const ir::Model& m, const runtime::CaseResult& c) {
  std::string out;
  for (const auto& w : c.wraps)
    out += fmt::format("{}{},{},{},{},{},{},{}\n", prefix(c), csv_text(m.element(w.element).name),
                       w.segment, csv_text(m.surface(w.surface).name), w.in_contact,
                       csv_num(w.wrap_angle), opt3(w.tangent_in), opt3(w.tangent_out));
  return out;
}

struct Kind {
  std::string_view name, header;
  std::string (*rows)(const ir::Model&, const runtime::CaseResult&);
};

const Kind kKinds[] = {
    {"nodes",
     "node,kind,x_mm,y_mm,z_mm,reaction_x_N,reaction_y_N,reaction_z_N,contact_x_N,"
     "contact_y_N,contact_z_N",
     nodes},
    {"joints", "joint,proximal,distal,flexion_deg,start_flexion_deg,change_deg", joints},
    {"moment_arms", "element,joint,axis_name,axis_x,axis_y,axis_z,moment_arm_mm", arms},
    {"joint_torques",
     "joint,axis_name,axis_x,axis_y,axis_z,torque_Nmm,other_torque_Nmm,balance_Nmm", torques},
    {"wraps",
     "element,segment,surface,in_contact,wrap_angle_rad,tangent_in_x_mm,tangent_in_y_mm,"
     "tangent_in_z_mm,tangent_out_x_mm,tangent_out_y_mm,tangent_out_z_mm",
     wraps},
};

}  // namespace

const std::vector<std::string>& csv_table_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out{"elements"};
    for (const Kind& k : kKinds) out.emplace_back(k.name);
    return out;
  }();
  return names;
}

std::string render_csv_table(const ir::Model& model, const std::vector<runtime::CaseResult>& cases,
                             std::string_view name) {
  for (const Kind& k : kKinds) {
    if (k.name != name) continue;
    std::string out = fmt::format("case,solver,{}\n", k.header);
    for (const auto& c : cases)
      if (c.report.converged()) out += k.rows(model, c);
    return out;
  }
  return render_csv(model, cases);
}

}  // namespace sinew::cli
