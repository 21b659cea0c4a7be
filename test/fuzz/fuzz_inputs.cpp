#include "test/fuzz/fuzz_inputs.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

#include "engine/pipeline.hpp"
#include "engine/session.hpp"
#include "frontend/compile.hpp"
#include "grammar/syntax.hpp"
#include "ir/verify.hpp"
#include "lint/lint.hpp"
#include "support/diagnostics.hpp"
#include "support/source.hpp"

namespace sinew::fuzz {

namespace {
// Statements that loops and instances may generate per input: enough to reach every code
// path of the expander, small enough that one input takes milliseconds.
constexpr size_t kFuzzExpansionLimit = 20'000;
/// Bytes of entities per input: a tree of instances stops at this, in milliseconds.
constexpr size_t kFuzzMemoryLimit = size_t{16} << 20;
/// Solver iterations and cases per input: each solve takes at most milliseconds.
constexpr int kFuzzIterations = 50;
constexpr size_t kFuzzCases = 3;

/// A converged case must be finite everywhere: anything else is a wrong answer.
void check_finite(const runtime::CaseResult& r) {
  if (!r.report.converged()) return;
  for (const auto& e : r.elements)
    if (!std::isfinite(e.tension) || !std::isfinite(e.length)) std::abort();
  for (const auto& n : r.nodes)
    for (double x : n.position)
      if (!std::isfinite(x)) std::abort();
}

void solve_all(const ir::Model& model, support::DiagnosticEngine& diags) {
  engine::CommonOptions common;
  common.max_iterations = kFuzzIterations;
  for (const char* solver : {"newton", "relax"}) {
    const runtime::SolverOptions options = engine::solver_options(common, solver);
    if (model.cases.empty()) {
      check_finite(engine::solve_and_report(model, std::nullopt, options, diags));
      continue;
    }
    for (size_t i = 0; i < model.cases.size() && i < kFuzzCases; ++i) {
      const ir::CaseId which(static_cast<int32_t>(i));
      check_finite(engine::solve_and_report(model, which, options, diags));
    }
  }
}
}  // namespace

bool parse_input(std::string_view text) {
  support::SourceManager sm;
  const support::FileId file = sm.add("fuzz.sinew", std::string(text));
  support::DiagnosticEngine diags(sm);
  syntax::File tree;
  return grammar::parse(file, sm, diags, tree);
}

bool compile_input(std::string_view text) {
  support::SourceManager sm;
  const support::FileId file = sm.add("fuzz.sinew", std::string(text));
  support::DiagnosticEngine diags(sm);
  frontend::CompileOptions options;
  options.expansion_limit = kFuzzExpansionLimit;
  options.memory_limit = kFuzzMemoryLimit;
  std::optional<ir::Model> model = frontend::compile(file, sm, diags, options);
  if (!model) return false;
  if (!ir::verify(*model, diags)) return false;
  lint::run(*model, diags);
  return !diags.has_errors();
}

bool pipeline_input(std::string_view text) {
  engine::Session session;
  const support::FileId file = session.sources().add("fuzz.sinew", std::string(text));
  frontend::CompileOptions options;
  options.expansion_limit = kFuzzExpansionLimit;
  options.memory_limit = kFuzzMemoryLimit;
  std::optional<ir::Model> model = engine::compile_and_verify(file, options, session);
  if (!model) return false;
  lint::run(*model, session.diags(), engine::lint_options(options));
  const bool clean = !session.diags().has_errors();
  solve_all(*model, session.diags());
  return clean;
}

}  // namespace sinew::fuzz
