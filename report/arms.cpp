#include "report/arms.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "report/table.hpp"

namespace sinew::cli {
namespace {

std::string axis_label(const ir::Model& m, const runtime::JointMechanics& jm, size_t joint,
                       size_t axis) {
  return fmt::format("{} {}", m.node(jm.joints[joint].node).name, jm.joints[joint].axes[axis].name);
}

std::string axis_text(const ir::Vec3& a) {
  return fmt::format("({}, {}, {})", fixed(a[0]), fixed(a[1]), fixed(a[2]));
}

/// Column index of every (joint, axis), in joint then axis order.
std::map<std::pair<size_t, size_t>, size_t> columns(const runtime::JointMechanics& jm) {
  std::map<std::pair<size_t, size_t>, size_t> out;
  for (size_t j = 0; j < jm.joints.size(); ++j)
    for (size_t a = 0; a < jm.joints[j].axes.size(); ++a) out.emplace(std::pair(j, a), out.size());
  return out;
}

std::string arm_table(const ir::Model& m, const runtime::JointMechanics& jm) {
  if (jm.moment_arms.empty()) return {};
  const auto col = columns(jm);
  std::vector<std::string> header{"element"};
  for (const auto& [ja, k] : col) header.push_back(axis_label(m, jm, ja.first, ja.second));
  std::vector<bool> numeric(header.size(), true);
  numeric[0] = false;
  Table t(header, numeric);
  std::map<int32_t, std::vector<std::string>> rows;  // element -> cells, in element order
  for (const auto& a : jm.moment_arms) {
    auto& row = rows[a.element.value];
    if (row.empty()) row.assign(header.size(), "");
    row[0] = m.element(a.element).name;
    row[1 + col.at({a.joint, a.axis})] = fixed(a.moment_arm);
  }
  for (auto& [id, row] : rows) t.add(std::move(row));
  return "\nmoment arms (mm): r = -dL/dtheta (> 0: turns the joint the positive way about the "
         "axis)\n" +
         t.str();
}

std::string torque_table(const ir::Model& m, const runtime::JointMechanics& jm) {
  Table t({"joint", "axis", "direction", "torque (N mm)", "other (N mm)", "balance (N mm)"},
          {false, false, false, true, true, true});
  for (const auto& q : jm.torques) {
    const auto& ax = jm.joints[q.joint].axes[q.axis];
    t.add({m.node(jm.joints[q.joint].node).name, ax.name, axis_text(ax.axis), fixed(q.torque),
           fixed(q.other), fixed(q.torque + q.other)});
  }
  return "\njoint torques: sum of T r; other: loads, supports, contacts, bones on the distal "
         "side\n" +
         t.str();
}

}  // namespace

runtime::JointMechanics case_mechanics(const ir::Model& model, const runtime::CaseResult& c) {
  std::optional<ir::CaseId> which;
  for (size_t i = 0; i < model.cases.size(); ++i)
    if (model.cases[i].name == c.name) which = ir::CaseId(static_cast<int32_t>(i));
  return runtime::joint_mechanics(model, c, which);
}

std::string mechanics_tables(const ir::Model& model, const runtime::JointMechanics& jm) {
  if (jm.joints.empty()) return {};
  return arm_table(model, jm) + torque_table(model, jm);
}

void json_mechanics(support::JsonWriter& w, const ir::Model& m, const runtime::JointMechanics& jm) {
  const auto vec = [&](std::string_view key, const ir::Vec3& v) {
    w.key(key).begin_array().value(v[0]).value(v[1]).value(v[2]).end_array();
  };
  w.key("moment_arms").begin_array();
  for (const auto& a : jm.moment_arms) {
    const auto& ax = jm.joints[a.joint].axes[a.axis];
    w.begin_object()
        .field("element", m.element(a.element).name)
        .field("joint", m.node(jm.joints[a.joint].node).name)
        .field("axis_name", ax.name);
    vec("axis", ax.axis);
    w.field("moment_arm_mm", a.moment_arm).end_object();
  }
  w.end_array().key("joint_torques").begin_array();
  for (const auto& q : jm.torques) {
    const auto& ax = jm.joints[q.joint].axes[q.axis];
    w.begin_object()
        .field("joint", m.node(jm.joints[q.joint].node).name)
        .field("axis_name", ax.name);
    vec("axis", ax.axis);
    w.field("torque_Nmm", q.torque)
        .field("other_torque_Nmm", q.other)
        .field("balance_Nmm", q.torque + q.other)
        .end_object();
  }
  w.end_array();
}

}  // namespace sinew::cli
