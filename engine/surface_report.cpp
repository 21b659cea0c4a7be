#include "engine/surface_report.hpp"

#include <fmt/format.h>

namespace sinew::engine {
namespace {

support::Span element_span(const ir::Model& m, ir::ElementId id) {
  const ir::ProvId p = m.element(id).prov;
  if (!p.valid() || p.index() >= m.provenance.size()) return {};
  return m.prov(p).span;
}

void add_frames(support::DiagnosticBuilder& d, const ir::Model& m, ir::ElementId id) {
  const ir::ProvId p = m.element(id).prov;
  if (!p.valid() || p.index() >= m.provenance.size()) return;
  for (const auto& f : m.prov(p).frames) d.note(f.what, f.span);
}

std::string_view kind_name(const ir::Surface& s) {
  return s.kind == ir::SurfaceKind::cylinder ? "cylinder" : "sphere";
}

std::string_view from_what(const ir::Surface& s) {
  return s.kind == ir::SurfaceKind::cylinder ? "its axis" : "its centre";
}

void end_inside(const ir::Model& m, const runtime::CaseResult& r, const runtime::SurfaceFinding& f,
                support::DiagnosticEngine& diags) {
  const ir::Element& e = m.element(f.element);
  const ir::Surface& s = m.surfaces.at(f.surface.index());
  auto d = diags.emit(
      support::Code::wrap_end_inside, element_span(m, f.element),
      fmt::format("strand `{}`: end node `{}` is inside {} `{}` that segment {} wraps (case `{}`)",
                  e.name, m.node(f.node).name, kind_name(s), s.name, f.segment, r.name),
      "wrap ignored");
  d.note(
      fmt::format("`{}` is {:.6g} mm from {} (radius {:.6g} mm, {:.3g} mm inside): no path "
                  "over the surface starts inside it, so the segment was solved straight",
                  m.node(f.node).name, f.radius - f.depth, from_what(s), f.radius, f.depth));
  d.help("move the node outside the surface (e.g. onto it), or drop the wrap");
  add_frames(d, m, f.element);
}

void pass_through(const ir::Model& m, const runtime::CaseResult& r,
                  const runtime::SurfaceFinding& f, support::DiagnosticEngine& diags) {
  const ir::Element& e = m.element(f.element);
  const ir::Surface& s = m.surfaces.at(f.surface.index());
  auto d = diags.emit(support::Code::passes_through_surface, element_span(m, f.element),
                      fmt::format("strand `{}` passes {:.3g} mm inside {} `{}` (case `{}`)", e.name,
                                  f.depth, kind_name(s), s.name, r.name),
                      fmt::format("segment {} runs through `{}`", f.segment, s.name));
  d.note(fmt::format(
      "at the solution, segment {} ({} -> {}) comes within {:.6g} mm of {} (radius {:.6g} mm) "
      "and {}: the surface does not act on this strand",
      f.segment, m.node(e.path.at(f.segment)).name, m.node(e.path.at(f.segment + 1)).name,
      f.radius - f.depth, from_what(s), f.radius,
      f.listed ? "wraps it, but the path over its surfaces in order does not touch it (it "
                 "overlaps the surface before it, or a tangent point lies inside it)"
               : "does not wrap it"));
  if (f.listed)
    d.help("keep a segment's wrap surfaces apart, or put a via node between them");
  else
    d.help(fmt::format("wrap it (wrap=over({}, {}, side)), or move the strand's nodes clear of it",
                       s.name, f.segment));
  add_frames(d, m, f.element);
}

void changed_side(const ir::Model& m, const runtime::CaseResult& r,
                  const runtime::SurfaceFinding& f, support::DiagnosticEngine& diags) {
  const ir::Element& e = m.element(f.element);
  const ir::Surface& s = m.surfaces.at(f.surface.index());
  auto d = diags.emit(support::Code::wrap_changed_side, element_span(m, f.element),
                      fmt::format("strand `{}` ended on the other side of {} `{}` than it wrapped "
                                  "at the start (case `{}`)",
                                  e.name, kind_name(s), s.name, r.name),
                      fmt::format("segment {} went through `{}`", f.segment, s.name));
  d.note(fmt::format(
      "at the start segment {} ({} -> {}) wrapped `{}`; at the solution it {} on the far side of "
      "{} ({:.0f} deg round): a wrap the short way round follows its ends, so the path crossed "
      "the surface on the way, which a real strand cannot do. This is an equilibrium of the "
      "model as written, not the one the draped strand reaches",
      f.segment, m.node(e.path.at(f.segment)).name, m.node(e.path.at(f.segment + 1)).name, s.name,
      f.still_wrapped ? "wraps it" : "runs straight", from_what(s), f.turn_deg));
  d.help(
      "start the nodes nearer the answer, add a via node or a contact that keeps the strand on "
      "its side, or (a cylinder) give the wrap a side: wrap=over(S, segment, +1 or -1)");
  add_frames(d, m, f.element);
}

}  // namespace

void report_surfaces(const ir::Model& model, const runtime::CaseResult& result,
                     support::DiagnosticEngine& diags) {
  for (const runtime::SurfaceFinding& f : result.surface_findings) {
    if (f.kind == runtime::SurfaceFinding::Kind::end_inside)
      end_inside(model, result, f, diags);
    else if (!result.report.converged())
      continue;
    else if (f.kind == runtime::SurfaceFinding::Kind::changed_side)
      changed_side(model, result, f, diags);
    else
      pass_through(model, result, f, diags);
  }
}

}  // namespace sinew::engine
