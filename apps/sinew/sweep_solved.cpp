// `sinew sweep --solve`: turn the joint to each angle and solve the case again there
// (runtime/posture_sweep.hpp). Each posture's solve is checked and reported as `sinew run`
// reports one (S7001 ..., with the angle as a note); a posture that did not solve keeps its
// rows, with no numbers (null in JSON, empty in CSV, "-" in the table), and exit code 3.
#include "apps/sinew/sweep_solved.hpp"

#include <fmt/format.h>

#include <numbers>

#include "apps/sinew/svg_picture.hpp"
#include "engine/pipeline.hpp"
#include "report/output.hpp"
#include "report/table.hpp"
#include "runtime/posture_sweep.hpp"
#include "support/json_writer.hpp"

namespace sinew::cli {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::string status_of(const runtime::Posture& p) {
  return std::string(runtime::to_string(p.report.status));
}

void json_posture(support::JsonWriter& w, const ir::Model& m, const runtime::Posture& p,
                  const runtime::PostureSweep& s) {
  const runtime::SolveReport& r = p.report;
  w.begin_object()
      .field("flexion_deg", svg::sweep_degrees(p.flexion))
      .field("status", status_of(p));
  w.field("iterations", r.iterations).field("residual_N", r.residual);
  w.key("rows").begin_array();
  for (size_t k = 0; k < s.strands.size(); ++k) {
    w.begin_object().field("element", m.element(s.strands[k]).name);
    w.field("crosses", static_cast<bool>(s.crosses[k]));
    if (p.held) {
      const runtime::ExcursionRow& row = p.rows[k];
      w.field("tension_N", *row.tension).field("slack", row.slack);
      w.field("length_mm", row.length).field("excursion_mm", row.excursion);
      w.field("moment_arm_mm", row.moment_arm);
    } else {
      for (const char* key : {"tension_N", "slack", "length_mm", "excursion_mm", "moment_arm_mm"})
        w.key(key).null();
    }
    w.end_object();
  }
  w.end_array().end_object();
}

std::string render_json(const ir::Model& m, const std::string& joint, const std::string& case_name,
                        const runtime::PostureSweep& s) {
  support::JsonWriter w;
  w.begin_object().field("sinew_sweep_version", 1).field("model", m.source);
  w.field("joint", joint).field("solved", true).field("case", case_name);
  w.key("postures").begin_array();
  for (const auto& p : s.postures) json_posture(w, m, p, s);
  w.end_array().end_object();
  return w.take() + '\n';
}

std::string render_csv(const ir::Model& m, const std::string& joint,
                       const runtime::PostureSweep& s) {
  std::string out =
      "joint,flexion_deg,status,element,crosses,tension_N,slack,length_mm,excursion_mm,"
      "moment_arm_mm\n";
  for (const auto& p : s.postures)
    for (size_t k = 0; k < s.strands.size(); ++k) {
      out += fmt::format("{},{},{},{},{}", csv_text(joint), csv_num(svg::sweep_degrees(p.flexion)),
                         status_of(p), csv_text(m.element(s.strands[k]).name),
                         s.crosses[k] ? "true" : "false");
      if (!p.held) {
        out += ",,,,,\n";
        continue;
      }
      const runtime::ExcursionRow& r = p.rows[k];
      out += fmt::format(",{},{},{},{},{}\n", csv_num(*r.tension), r.slack ? "true" : "false",
                         csv_num(r.length), csv_num(r.excursion), csv_num(r.moment_arm));
    }
  return out;
}

std::string render_table(const ir::Model& m, const std::string& joint, const std::string& case_name,
                         const runtime::PostureSweep& s) {
  Table t({"flexion (deg)", "element", "crosses", "tension (N)", "slack", "length (mm)",
           "excursion (mm)", "moment arm (mm)", "status"},
          {true, false, false, true, false, true, true, true, false});
  for (const auto& p : s.postures)
    for (size_t k = 0; k < s.strands.size(); ++k) {
      const std::string name = m.element(s.strands[k]).name;
      const char* crosses = s.crosses[k] ? "yes" : "no";
      if (!p.held) {
        t.add({fixed(svg::sweep_degrees(p.flexion)), name, crosses, "-", "-", "-", "-", "-",
               status_of(p)});
        continue;
      }
      const runtime::ExcursionRow& r = p.rows[k];
      t.add({fixed(svg::sweep_degrees(p.flexion)), name, crosses, fixed(*r.tension),
             r.slack ? "yes" : "no", fixed(r.length), fixed(r.excursion), fixed(r.moment_arm),
             status_of(p)});
    }
  return fmt::format(
             "joint `{}` turned about its flexion axis, case `{}` solved again at each posture\n\n",
             joint, case_name) +
         t.str();
}

std::string render(const SweepArgs& args, const ir::Model& m, const std::string& joint,
                   const std::string& case_name, const runtime::PostureSweep& s) {
  if (args.format == "json") return render_json(m, joint, case_name, s);
  if (args.format == "csv") return render_csv(m, joint, s);
  if (args.format == "table") return render_table(m, joint, case_name, s);
  std::vector<runtime::ExcursionRow> rows;  // svg: the postures that solved
  for (const auto& p : s.postures) rows.insert(rows.end(), p.rows.begin(), p.rows.end());
  return svg::render_sweep(
      m, joint, rows,
      fmt::format("{}: re-solved sweep about {} (case {})", m.source, joint, case_name));
}

}  // namespace

int solved_sweep(const SweepArgs& args, const ir::Model& m, std::optional<ir::CaseId> which,
                 const runtime::CaseResult& solved, const runtime::Joint& joint,
                 std::span<const double> flexions, Session& session) {
  const std::string name = m.node(joint.node).name;
  const runtime::SolverOptions options = engine::solver_options(args.common, "newton");
  bool all_solved = true, held = true;
  const auto report = [&](const ir::Model& pose, const runtime::CaseResult& result,
                          const runtime::Posture& p) {
    const support::ContextScope at(
        session.diags(),
        {support::Severity::note,
         fmt::format("at {} = {:g} deg of the posture sweep", name, svg::sweep_degrees(p.flexion)),
         std::nullopt});
    engine::report_result(pose, result, options, session.diags());
    all_solved = all_solved && p.report.converged();
    held = !p.report.converged() || p.held;
    if (!held)
      session.diags().emit_global(
          support::Code::bad_option_value,
          fmt::format("`--solve`: case `{}` does not hold `{}` where it is turned: solved at "
                      "{:.6g} deg for {:.6g} deg (its bones move; a case in `mode forces` holds "
                      "them)",
                      solved.name, name, p.solved_flexion / kDeg, svg::sweep_degrees(p.flexion)));
    return held;
  };
  const runtime::PostureSweep s =
      runtime::posture_sweep(m, solved, which, options, joint, flexions, report);
  if (!held) return kUsage;
  if (!write_output(render(args, m, name, solved.name, s), args.output, session)) return kUsage;
  return all_solved ? kOk : kNotConverged;
}

}  // namespace sinew::cli
