#include "engine/solve_report.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "lint/lint.hpp"

namespace sinew::engine {
namespace {

support::Span node_span(const ir::Model& m, ir::NodeId id) {
  if (!id.valid() || id.index() >= m.nodes.size()) return {};
  ir::ProvId p = m.node(id).prov;
  if (!p.valid() || p.index() >= m.provenance.size()) return {};
  return m.prov(p).span;
}

std::string node_label(const ir::Model& m, ir::NodeId id) {
  if (!id.valid() || id.index() >= m.nodes.size()) return "an unknown node";
  return fmt::format("node `{}`", m.node(id).name);
}

// The instantiation frames of the node (loop index, instance path) as trailing notes.
void add_frames(support::DiagnosticBuilder& d, const ir::Model& m, ir::NodeId id) {
  if (!id.valid() || id.index() >= m.nodes.size()) return;
  ir::ProvId p = m.node(id).prov;
  if (!p.valid() || p.index() >= m.provenance.size()) return;
  for (const auto& f : m.prov(p).frames) d.note(f.what, f.span);
}

// S7004: the first unloaded node at its statement, the others counted and named (a few).
void report_unloaded(const ir::Model& model, const runtime::CaseResult& result,
                     support::DiagnosticEngine& diags) {
  const auto& nodes = result.report.unloaded;
  if (nodes.empty()) return;
  const ir::NodeId first = nodes.front();
  auto d = diags.emit(
      support::Code::unloaded_node, node_span(model, first),
      fmt::format("{} carries no force in case `{}`", node_label(model, first), result.name),
      "position undetermined");
  d.note(
      "every element at it is slack or unstressed (0 N) and nothing loads it, so any nearby "
      "position is an equilibrium too: it was held where the solve left it; the tensions are "
      "exact");
  if (nodes.size() > 1) {
    std::string names;
    for (size_t i = 1; i < nodes.size() && i < 6; ++i)
      names += fmt::format("{}`{}`", i > 1 ? ", " : "", model.node(nodes[i]).name);
    if (nodes.size() > 6) names += ", ...";
    d.note(fmt::format("{} more node{} like it: {}", nodes.size() - 1, nodes.size() > 2 ? "s" : "",
                       names));
  }
  d.help("load it, shorten its strands so they become taut, or ground it if its position matters");
  add_frames(d, model, first);
}

// S7005: converged within the rounding floor, above the requested tolerance (newton) or
// threshold (relax).
void report_floor(const ir::Model& model, const runtime::CaseResult& result,
                  const runtime::SolverOptions& options, support::DiagnosticEngine& diags) {
  const runtime::SolveReport& r = result.report;
  if (r.floor <= 0) return;
  const bool relax = r.solver == runtime::SolverKind::relax;
  auto d = diags.emit(
      support::Code::rounding_floor, node_span(model, r.worst_node),
      fmt::format("case `{}`: the {} {} N is below the rounding floor at {}", result.name,
                  relax ? "threshold" : "tolerance", relax ? options.threshold : options.tolerance,
                  node_label(model, r.worst_node)),
      fmt::format("floor {:.3g} N here", r.floor));
  d.note(
      fmt::format("{} stopped at a largest residual of {:.3g} N, within the rounding of the forces "
                  "that meet at every node: no step can lower it",
                  relax ? "relax" : "newton", r.residual));
  d.help(
      fmt::format("the results are as balanced as doubles allow; a {} at or above the floor "
                  "(`--{} {:.1e}` on the command line) accepts them without this warning",
                  relax ? "threshold" : "tolerance", relax ? "threshold" : "tolerance",
                  std::max(r.floor, r.residual) * 1.5));
  add_frames(d, model, r.worst_node);
}

// newton's strategies, each with how it ended: "tried newton (max_iterations after 500
// iterations), continuation (...), relax+newton (...)".
std::string attempts_line(const runtime::SolveReport& r) {
  std::string out = "newton tried, in turn:";
  for (size_t i = 0; i < r.attempts.size(); ++i) {
    const auto& a = r.attempts[i];
    const std::string residual = a.status == runtime::Status::non_finite
                                     ? std::string()
                                     : fmt::format(", residual {:.3g} N", a.residual);
    out += fmt::format(
        "{} {} ({} after {} iterations{}{})", i ? ";" : "", a.strategy,
        runtime::to_string(a.status), a.iterations,
        a.relax_iterations ? fmt::format(" and {} of relax", a.relax_iterations) : std::string(),
        residual);
  }
  return out;
}

// A failed solve that a lint explains (a part held by no ground, a mechanism): `sinew run`
// runs no lints, so the reason is added to the failure itself, at most three of them.
void add_lint_reasons(const ir::Model& model, support::DiagnosticBuilder& d,
                      const support::DiagnosticEngine& diags) {
  support::DiagnosticEngine scratch(diags.sources());
  lint::run(model, scratch);
  size_t added = 0;
  for (const auto& f : scratch.diagnostics()) {
    if (f.code != support::Code::lint_floating_part && f.code != support::Code::lint_mechanism)
      continue;
    if (added++ == 3) break;
    std::optional<support::Span> where;
    if (const auto* l = f.primary()) where = l->span;
    d.note(fmt::format("the lint {} explains why: {}", support::code_info(f.code).code, f.message),
           where);
  }
}

// S7012: an equilibrium that a small displacement leaves downhill (runtime/stability.hpp).
void report_unstable(const ir::Model& model, const runtime::CaseResult& result,
                     support::DiagnosticEngine& diags) {
  const runtime::SolveReport& r = result.report;
  const auto& v = r.free_direction;
  auto d = diags.emit(
      support::Code::unstable_equilibrium, node_span(model, r.worst_node),
      fmt::format("the equilibrium found in case `{}` is unstable: a small displacement of {} "
                  "along ({:.3g}, {:.3g}, {:.3g}) lowers the energy",
                  result.name, node_label(model, r.worst_node), v[0], v[1], v[2]),
      "unstable here");
  d.note(fmt::format("{} balanced the forces (residual {:.3g} N) at a saddle of the energy: {}",
                     runtime::to_string(r.solver), r.residual, r.detail));
  d.help(
      "the results are not reported as converged; start the solve off the saddle (move the node "
      "slightly along that direction), or hold the node sideways (a strut in compression needs "
      "more than its tendons' T / l to stay straight)");
  add_frames(d, model, r.worst_node);
}

}  // namespace

void report_unsolved(const ir::Model& model, const runtime::CaseResult& result,
                     const runtime::SolverOptions& options, support::DiagnosticEngine& diags) {
  const runtime::SolveReport& r = result.report;
  if (r.converged()) {
    report_floor(model, result, options, diags);
    return report_unloaded(model, result, diags);
  }
  support::Span span = node_span(model, r.worst_node);
  std::string who = node_label(model, r.worst_node);
  std::string solver(runtime::to_string(r.solver));
  if (r.status == runtime::Status::mechanism) {
    const auto& v = r.free_direction;
    auto d = diags.emit(support::Code::mechanism, span,
                        fmt::format("{} is a mechanism in case `{}`", who, result.name),
                        "can move freely here");
    d.note(fmt::format("it can move along ({:.3g}, {:.3g}, {:.3g}) with no force resisting", v[0],
                       v[1], v[2]));
    if (!r.detail.empty()) d.note(r.detail);
    if (r.attempts.size() > 1) d.note(attempts_line(r));
    add_lint_reasons(model, d, diags);
    d.help("ground the node, or connect it to elements that hold it in that direction");
    add_frames(d, model, r.worst_node);
    return;
  }
  if (r.status == runtime::Status::unstable) return report_unstable(model, result, diags);
  bool nan = r.status == runtime::Status::non_finite;
  auto d = diags.emit(nan ? support::Code::non_finite : support::Code::not_converged, span,
                      nan ? fmt::format("case `{}` produced a non-finite value", result.name)
                          : fmt::format("case `{}` did not reach equilibrium", result.name),
                      fmt::format("largest residual at {}", who));
  d.note(fmt::format("{} stopped ({}) after {} iterations", solver, runtime::to_string(r.status),
                     r.iterations));
  if (!nan)  // (a non-finite state has no residual worth printing)
    d.note(fmt::format(
        "largest residual {:.6g} N at {} (threshold {} N)", r.residual, who,
        r.solver == runtime::SolverKind::relax ? options.threshold : options.tolerance));
  if (!r.detail.empty()) d.note(r.detail);
  if (r.attempts.size() > 1) d.note(attempts_line(r));
  if (!nan) add_lint_reasons(model, d, diags);
  if (r.solver == runtime::SolverKind::relax && !nan)
    d.help("try `--max-iterations`, a smaller `--under-relaxation` or `--solver newton`");
  add_frames(d, model, r.worst_node);
}

}  // namespace sinew::engine
