// `sinew sweep FILE --joint NAME=FROM..TO:STEP`: solve one case for its posture, then turn
// that joint's distal side rigidly through the flexion angles FROM, FROM + STEP, ..., TO (deg)
// and tabulate every strand that crosses it: length, excursion and moment arm at each angle
// (kinematic: the network is not re-solved; docs/physics.md, "Excursions"). With --solve the
// case is solved again at each angle and the tensions join the rows (sweep_solved.cpp).
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "apps/sinew/command_frame.hpp"
#include "apps/sinew/commands.hpp"
#include "apps/sinew/svg_picture.hpp"
#include "apps/sinew/sweep_solved.hpp"
#include "engine/pipeline.hpp"
#include "report/output.hpp"
#include "report/table.hpp"
#include "runtime/excursion.hpp"
#include "support/json_writer.hpp"

namespace sinew::cli {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct JointRange {
  std::string joint;
  std::vector<double> flexions;  ///< rad
};

/// A number, optionally followed by "deg".
std::optional<double> degrees(std::string_view s) {
  if (s.ends_with("deg")) s.remove_suffix(3);
  double v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// Flexion is the angle between the joint's bones, 0 with them in line, 180 folded onto each
/// other: past 180 the distal bone would pass through the proximal one. A negative flexion is
/// hyperextension (turned the other way about the flexion axis), allowed to -90, beyond any
/// joint's (docs/cli.md, `sinew sweep`).
constexpr double kMinFlexionDeg = -90, kMaxFlexionDeg = 180;
constexpr double kMaxAngles = 10000;

/// A parsed --joint range, or why it is not one.
struct ParsedRange {
  std::optional<JointRange> range;
  std::string error;
};

/// NAME=FROM..TO:STEP (deg; FROM <= TO within -90..180, STEP > 0, at most 10 000 angles).
ParsedRange parse_range(const std::string& text) {
  const auto fail = [&](const std::string& why) { return ParsedRange{std::nullopt, why}; };
  const size_t eq = text.find('='), dots = text.find(".."), colon = text.rfind(':');
  if (eq == std::string::npos || dots == std::string::npos || colon == std::string::npos ||
      !(eq < dots && dots < colon) || eq == 0)
    return fail(fmt::format("`--joint {}`: expected NAME=FROM..TO:STEP in degrees "
                            "(e.g. PIP=0..90deg:5deg)",
                            text));
  const auto from = degrees(std::string_view(text).substr(eq + 1, dots - eq - 1));
  const auto to = degrees(std::string_view(text).substr(dots + 2, colon - dots - 2));
  const auto step = degrees(std::string_view(text).substr(colon + 1));
  if (!from || !to || !step)
    return fail(fmt::format("`--joint {}`: FROM, TO and STEP must be numbers of degrees "
                            "(e.g. PIP=0..90deg:5deg)",
                            text));
  for (const double a : {*from, *to})
    if (a < kMinFlexionDeg || a > kMaxFlexionDeg)
      return fail(fmt::format("`--joint {}`: flexion {:g} deg is outside {:g}..{:g} deg "
                              "(0: bones in line; negative: hyperextension)",
                              text, a, kMinFlexionDeg, kMaxFlexionDeg));
  if (*step <= 0)
    return fail(fmt::format("`--joint {}`: STEP must be positive, not {:g} deg", text, *step));
  if (*to < *from)
    return fail(fmt::format("`--joint {}`: the range descends ({:g} > {:g}); write it "
                            "ascending, FROM <= TO",
                            text, *from, *to));
  const double count = std::floor((*to - *from) / *step + 1e-9) + 1;
  if (count > kMaxAngles)
    return fail(fmt::format("`--joint {}`: {:g} angles, more than the {:g} a sweep may have; "
                            "use a larger STEP",
                            text, count, kMaxAngles));
  JointRange r{text.substr(0, eq), {}};
  const auto n = static_cast<int>(count) - 1;
  // + 0.0: a range from -0 starts at 0, never printed "-0".
  for (int k = 0; k <= n; ++k) r.flexions.push_back((*from + k * *step) * kDeg + 0.0);
  return {r, {}};
}

std::string render(const SweepArgs& args, const ir::Model& m, const std::string& joint,
                   const std::vector<runtime::ExcursionRow>& rows) {
  if (args.format == "json") {
    support::JsonWriter w;
    w.begin_object().field("sinew_sweep_version", 1).field("model", m.source);
    w.field("joint", joint).key("rows").begin_array();
    for (const auto& r : rows)
      w.begin_object()
          .field("flexion_deg", svg::sweep_degrees(r.flexion))
          .field("element", m.element(r.element).name)
          .field("length_mm", r.length)
          .field("excursion_mm", r.excursion)
          .field("moment_arm_mm", r.moment_arm)
          .end_object();
    w.end_array().end_object();
    return w.take() + '\n';
  }
  if (args.format == "svg")
    return svg::render_sweep(
        m, joint, rows, fmt::format("{}: moment arms and excursions about {}", m.source, joint));
  if (args.format == "csv") {
    std::string out = "joint,flexion_deg,element,length_mm,excursion_mm,moment_arm_mm\n";
    for (const auto& r : rows)
      out +=
          fmt::format("{},{},{},{},{},{}\n", csv_text(joint),
                      csv_num(svg::sweep_degrees(r.flexion)), csv_text(m.element(r.element).name),
                      csv_num(r.length), csv_num(r.excursion), csv_num(r.moment_arm));
    return out;
  }
  Table t({"flexion (deg)", "element", "length (mm)", "excursion (mm)", "moment arm (mm)"},
          {true, false, true, true, true});
  for (const auto& r : rows)
    t.add({fixed(svg::sweep_degrees(r.flexion)), m.element(r.element).name, fixed(r.length),
           fixed(r.excursion), fixed(r.moment_arm)});
  return fmt::format(
             "joint `{}` turned about its flexion axis (kinematic: the network is not "
             "re-solved)\n\n",
             joint) +
         t.str();
}

int sweep(const SweepArgs& args, const ir::Model& m, Session& session) {
  const auto usage = [&](const std::string& message) {
    session.diags().emit_global(support::Code::bad_option_value, message);
    return kUsage;
  };
  const ParsedRange parsed = parse_range(args.joint);
  const std::optional<JointRange>& range = parsed.range;
  if (!range) return usage(parsed.error);
  std::optional<ir::CaseId> which;
  if (!args.case_name.empty()) {
    for (size_t i = 0; i < m.cases.size(); ++i)
      if (m.cases[i].name == args.case_name) which = ir::CaseId(static_cast<int32_t>(i));
    if (!which) return usage(fmt::format("`{}` has no case `{}`", m.source, args.case_name));
  } else if (!m.cases.empty()) {
    which = ir::CaseId(0);
  }
  const runtime::CaseResult c =
      solve_and_report(m, which, solver_options(args.common, "newton"), session.diags());
  if (!c.report.converged()) return kNotConverged;
  std::vector<ir::Vec3> x;
  for (const auto& n : c.nodes) x.push_back(n.position);
  const auto joints = runtime::find_joints(m, x);
  const auto j = std::find_if(joints.begin(), joints.end(), [&](const runtime::Joint& jt) {
    return m.node(jt.node).name == range->joint;
  });
  if (j == joints.end())
    return usage(fmt::format("`{}` has no joint `{}` (a node where exactly two bones end)",
                             m.source, range->joint));
  if (args.solve) return solved_sweep(args, m, which, c, *j, range->flexions, session);
  const auto rows = runtime::excursion_sweep(m, x, *j, range->flexions);
  if (!write_output(render(args, m, range->joint, rows), args.output, session)) return kUsage;
  return kOk;
}

}  // namespace

CLI::App* add_sweep(CLI::App& app, SweepArgs& args) {
  CLI::App* sub = app.add_subcommand(
      "sweep", "turn one joint through a range of angles: strand lengths, excursions, moment arms");
  sub->add_option("FILE", args.file, "the model (.sinew)")->required();
  sub->add_option("--joint", args.joint, "NAME=FROM..TO:STEP, flexion angles in deg")->required();
  sub->add_option("--case", args.case_name, "the case whose posture is swept (default: first)");
  sub->add_option("--format", args.format,
                  "table (default), csv, json or svg (moment arm and excursion against angle)")
      ->check(CLI::IsMember({"table", "csv", "json", "svg"}));
  sub->add_option("-o,--output", args.output, "write results here (whole or not at all)");
  sub->add_flag("--solve", args.solve,
                "solve the case again at every angle: each strand's tension per posture "
                "(default: kinematic, the network as solved once)");
  add_common_options(*sub, args.common);
  return sub;
}

int run_sweep(const SweepArgs& args) {
  return on_compiled_model(args.common, args.file,
                           [&](const ir::Model& model, const auto&, Session& session) {
                             return sweep(args, model, session);
                           });
}

}  // namespace sinew::cli
