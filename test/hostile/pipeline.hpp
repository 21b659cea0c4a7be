// The whole pipeline for the hostility tests: text -> the engine's compile + verify -> lint ->
// solve every case with both solvers through the engine's solve step (S7xxx reported as `sinew
// run` reports them), keeping each diagnostic's code and every number the runtime returned, so
// a test can say "a clear diagnostic (with a code and a span) or a correct result".
#pragma once
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "engine/pipeline.hpp"
#include "engine/session.hpp"
#include "ir/verify.hpp"
#include "lint/lint.hpp"
#include "runtime/solve.hpp"
#include "support/diagnostics.hpp"
#include "support/render.hpp"

namespace sinew::hostile {

struct Outcome {
  engine::Session session;
  support::SourceManager& sm = session.sources();
  support::DiagnosticEngine& diags = session.diags();
  std::optional<ir::Model> model;  ///< set when it compiled and verified
  std::vector<runtime::CaseResult> newton, relax;

  std::vector<std::string> codes() const {
    std::vector<std::string> out;
    for (const auto& d : diags.sorted()) out.emplace_back(support::code_info(d.code).code);
    return out;
  }
  bool has_code(std::string_view prefix) const {
    for (const auto& c : codes())
      if (c.rfind(prefix, 0) == 0) return true;
    return false;
  }
  /// Every error has a code and a source span (or is a global one about a file).
  bool errors_have_spans() const {
    for (const auto& d : diags.diagnostics())
      if (d.severity == support::Severity::error && d.primary() == nullptr) return false;
    return true;
  }
  std::string text() const { return support::render_text_all(diags.sorted(), sm); }
};

inline bool finite(const ir::Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

/// No NaN or infinity anywhere in a result.
inline bool all_finite(const runtime::CaseResult& r) {
  if (!std::isfinite(r.report.residual)) return false;
  for (const auto& e : r.elements)
    if (!std::isfinite(e.tension) || !std::isfinite(e.length) || !std::isfinite(e.rest_length))
      return false;
  for (const auto& n : r.nodes)
    if (!finite(n.position) || (n.reaction && !finite(*n.reaction))) return false;
  for (const auto& s : r.surfaces)
    if (!finite(s.reaction)) return false;
  return true;
}

inline std::vector<runtime::CaseResult> solve_all(const ir::Model& m, runtime::SolverKind kind,
                                                  support::DiagnosticEngine& diags) {
  runtime::SolverOptions options;
  options.solver = kind;
  std::vector<runtime::CaseResult> out;
  if (m.cases.empty()) {
    out.push_back(engine::solve_and_report(m, std::nullopt, options, diags));
  } else {
    for (size_t c = 0; c < m.cases.size(); ++c)
      out.push_back(
          engine::solve_and_report(m, ir::CaseId(static_cast<int32_t>(c)), options, diags));
  }
  return out;
}

/// Lints and solves a verified `model` into `o`.
inline void lint_and_solve(Outcome& o, ir::Model model, const frontend::CompileOptions& options) {
  lint::run(model, o.diags, engine::lint_options(options));
  o.newton = solve_all(model, runtime::SolverKind::newton, o.diags);
  o.relax = solve_all(model, runtime::SolverKind::relax, o.diags);
  o.model = std::move(model);
}

/// Verifies, lints and solves `model` built in C++ (no source to compile) into `o`.
inline void check_and_solve(Outcome& o, ir::Model model) {
  if (!ir::verify(model, o.diags)) return;
  lint_and_solve(o, std::move(model), {});
}

/// Compiles `text` with `--set NAME=VALUE` overrides, then check_and_solve.
inline void run_text(Outcome& o, const std::string& text,
                     const std::vector<std::pair<std::string, std::string>>& sets = {}) {
  frontend::CompileOptions options;
  for (const auto& [name, value] : sets) {
    const std::string arg = name + "=" + value;
    const support::FileId f = o.sm.add("<command line>", arg);
    const auto begin = static_cast<uint32_t>(name.size() + 1);
    options.sets.push_back({name, value, {f, begin, static_cast<uint32_t>(arg.size())}});
  }
  const support::FileId file = o.sm.add("hostile.sinew", text);
  auto model = engine::compile_and_verify(file, options, o.session);
  if (model) lint_and_solve(o, std::move(*model), options);
}

}  // namespace sinew::hostile
