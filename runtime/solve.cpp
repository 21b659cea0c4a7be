#include "runtime/solve.hpp"

#include <fmt/format.h>

#include <cmath>

#include "runtime/packed.hpp"
#include "runtime/setup_cache.hpp"
#include "runtime/solvers.hpp"
#include "runtime/stability.hpp"
#include "runtime/strategy.hpp"
#include "runtime/surface_check.hpp"

namespace sinew::runtime {
namespace {

using Eigen::Index;
using Eigen::Vector3d;

Index col(size_t i) { return static_cast<Index>(i); }

ir::Vec3 to_vec(const Vector3d& v) {
  const auto clean = [](double x) { return std::isfinite(x) ? x : 0.0; };
  return {clean(v.x()), clean(v.y()), clean(v.z())};
}
double clean(double x) { return std::isfinite(x) ? x : 0.0; }

void fill_nodes(const ir::Model& ir_model, const Model& model, const Workspace& ws,
                CaseResult& out) {
  out.nodes.resize(model.nodes());
  for (size_t i = 0; i < model.nodes(); ++i) {
    NodeResult& r = out.nodes[i];
    r.position = to_vec(ws.x.col(col(i)));
    if (!model.is_primary[i]) {  // insertion: the force the bone supplies to hold it there
      r.reaction = to_vec(-ws.force.col(col(i)));
      continue;
    }
    const Vector3d f = ws.primary_force.col(col(i));
    const uint8_t dof = model.dof_count[i];
    if (dof == 0) {
      r.reaction = to_vec(-f);
    } else if (dof < 3 && ir_model.nodes[i].kind != ir::NodeKind::free) {
      // Hinge / slider: the joint takes the part of the load its kind does not let it follow.
      const auto b = model.basis[i].leftCols(dof);
      r.reaction = to_vec(-(f - b * (b.transpose() * f)));
    }
  }
}

void fill_contacts(const Model& model, const Workspace& ws, CaseResult& out) {
  for (size_t c = 0; c < model.contacts.size(); ++c) {
    auto& slot = out.nodes[static_cast<size_t>(model.contacts[c].node)].contact;
    const Vector3d f = ws.contact_force[c] * ws.contact_normal[c];
    const ir::Vec3 before = slot.value_or(ir::Vec3{});
    slot = to_vec(f + Vector3d(before[0], before[1], before[2]));
  }
}

void fill_elements(const ir::Model& ir_model, const Model& model, const Workspace& ws,
                   CaseResult& out) {
  out.elements.resize(model.elements());
  for (size_t e = 0; e < model.elements(); ++e) {
    ElementResult& r = out.elements[e];
    const double r0 = ir_model.elements[e].radius;
    r.radius = model.laws[e].constant_volume && ws.length[e] > 0
                   ? r0 * std::sqrt(model.laws[e].rest_length / ws.length[e])
                   : r0;
    r.tension = clean(ws.tension[e]);
    r.length = clean(ws.length[e]);
    r.rest_length = model.laws[e].rest_length;
    r.slack = !model.compresses[e] && r.tension <= 0;
  }
}

void fill_surfaces(const Model& model, const Workspace& ws, CaseResult& out) {
  out.surfaces.resize(model.surfaces.size());
  for (size_t s = 0; s < model.surfaces.size(); ++s)
    out.surfaces[s].reaction = to_vec(ws.surface_force.col(col(s)));
  for (const PackedWrap& w : model.wraps) {
    const SegmentGeometry& g = ws.wrap[static_cast<size_t>(&w - model.wraps.data())];
    WrapResult r;
    r.element = ir::ElementId(w.element);
    r.segment = static_cast<uint32_t>(w.segment);
    r.surface = ir::SurfaceId(w.surface);
    r.in_contact = g.wrapped;
    r.wrap_angle = clean(g.angle);
    r.tangent_in = to_vec(g.tangent_a);
    r.tangent_out = to_vec(g.tangent_b);
    out.wraps.push_back(r);
  }
}

/// A converged state where an element pulls through a zero-length segment is no equilibrium
/// (the pull has no direction; e.g. a force source that dragged its node onto its anchor).
void check_collapsed(const ir::Model& ir_model, const Model& model, const Workspace& ws,
                     double min_tension, SolveReport& report) {
  if (!report.converged()) return;
  const int32_t p = collapsed_segment(model, ws, min_tension);
  if (p < 0) return;
  size_t e = 0;
  while (model.path_begin[e + 1] <= static_cast<uint32_t>(p)) ++e;
  const auto a = static_cast<size_t>(model.path_nodes[static_cast<size_t>(p)]);
  const auto b = static_cast<size_t>(model.path_nodes[static_cast<size_t>(p) + 1]);
  const size_t moving = model.dof_count[static_cast<size_t>(model.source[a][0])] > 0 ? a : b;
  report.status = Status::diverged;
  report.worst_node = ir::NodeId(static_cast<int32_t>(moving));
  report.residual = std::abs(ws.tension[e]);
  report.unloaded.clear();
  report.detail = fmt::format(
      "element `{}` pulls with {:.3g} N through a segment of zero length ({} on {}): a pull with "
      "no direction, so this is no equilibrium; nothing in the model can balance the load",
      ir_model.elements[e].name, ws.tension[e], ir_model.nodes[a].name, ir_model.nodes[b].name);
}

/// A solve that stopped short with an end of a wrapped segment on (or inside) its surface:
/// there the path over it is not defined past the surface (straight inside), which is where
/// placements that pull a node into a bone its strand wraps end. Said in the report.
void explain_wrap_end(const ir::Model& ir_model, const Model& model, const Workspace& ws,
                      SolveReport& report) {
  if (report.converged() || report.status == Status::mechanism ||
      report.status == Status::non_finite)
    return;
  const WrapEnd end = lowest_wrap_end(model, ws.x, 1e-3);
  if (end.wrap < 0) return;
  const PackedWrap& w = model.wraps[static_cast<size_t>(end.wrap)];
  const ir::Surface& s = ir_model.surfaces[static_cast<size_t>(w.surface)];
  if (!report.detail.empty()) report.detail += "; ";
  report.detail += fmt::format(
      "where it stopped, node `{}` is {} {} `{}` ({:.3g} mm), which segment {} of `{}` wraps: the "
      "path over a surface is not defined from inside it, and the forces may be pulling the "
      "node into it",
      ir_model.nodes[static_cast<size_t>(end.node)].name, end.height < 0 ? "inside" : "on",
      s.kind == ir::SurfaceKind::sphere ? "sphere" : "cylinder", s.name, std::abs(end.height),
      w.segment, ir_model.elements[static_cast<size_t>(w.element)].name);
}

}  // namespace

CaseResult collect_result(const ir::Model& ir_model, const Model& model, const Workspace& ws,
                          SolveReport report, double min_tension) {
  CaseResult out;
  out.report = std::move(report);
  check_stability(model, ws, min_tension, out.report);  // stability.hpp
  check_collapsed(ir_model, model, ws, min_tension, out.report);
  explain_wrap_end(ir_model, model, ws, out.report);
  fill_nodes(ir_model, model, ws, out);
  fill_contacts(model, ws, out);
  fill_elements(ir_model, model, ws, out);
  fill_surfaces(model, ws, out);
  out.surface_findings = check_surfaces(ir_model, model, ws);
  return out;
}

CaseResult solve_case(const ir::Model& ir_model, std::optional<ir::CaseId> which,
                      const SolverOptions& options) {
  return solve_case(ir_model, which, options, nullptr);
}

CaseResult solve_case(const ir::Model& ir_model, std::optional<ir::CaseId> which,
                      const SolverOptions& options, SetupCache* setups) {
  const Model model = lower(ir_model, which);
  Workspace state;
  SolveReport report;
  if (options.solver == SolverKind::relax) {
    init_workspace(model, state);
    report = relax(model, state, options);
    check_report(model, state, options.threshold, report);
    check_relax_mechanism(model, state, options, report);
  } else {
    report = solve_newton(model, options, state, setups);
  }
  const double min_tension =
      options.solver == SolverKind::relax ? options.threshold : options.tolerance;
  CaseResult out = collect_result(ir_model, model, state, std::move(report), min_tension);
  out.name = which ? ir_model.cases.at(which->index()).name : "default";
  return out;
}

std::string_view to_string(SolverKind k) { return k == SolverKind::relax ? "relax" : "newton"; }

std::string_view to_string(Status s) {
  switch (s) {
    case Status::converged:
      return "converged";
    case Status::max_iterations:
      return "max_iterations";
    case Status::diverged:
      return "diverged";
    case Status::mechanism:
      return "mechanism";
    case Status::non_finite:
      return "non_finite";
    case Status::unverified:
      return "unverified";
    case Status::unstable:
      return "unstable";
  }
  return "?";
}

}  // namespace sinew::runtime
