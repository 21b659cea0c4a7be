// What the public API's handles hold (include/sinew/sinew.hpp): the engine's session (its
// sources outlive every diagnostic that points into them), the verified IR, and the summaries
// handed out by reference.
#pragma once
#include <memory>
#include <optional>

#include "engine/session.hpp"
#include "frontend/compile.hpp"
#include "ir/model.hpp"
#include "runtime/solve.hpp"
#include "sinew/sinew.hpp"

namespace sinew {

struct Diagnostics::Impl {
  std::shared_ptr<const engine::Session> session;  ///< owns the SourceManager
  std::vector<support::Diagnostic> raw;            ///< in source order
  std::vector<Diagnostic> values;
  size_t errors = 0, warnings = 0;
};

/// A snapshot of `engine`'s diagnostics as values.
Diagnostics snapshot(std::shared_ptr<const engine::Session> session,
                     const support::DiagnosticEngine& engine);

/// How a model was compiled, so that a Solver can compile it again with other params.
struct CompileSource {
  std::optional<std::string> path;  ///< compile_file
  std::string text, name;           ///< compile_string
  CompileOptions options;
};

struct Model::Impl {
  std::shared_ptr<engine::Session> session;
  ir::Model ir;
  CompileSource source;
  Diagnostics diagnostics;
  std::vector<NodeInfo> nodes;
  std::vector<ElementInfo> elements;
};

/// Compiles `source`; the model is null when an error was reported.
Compilation compile_source(const CompileSource& source);

/// The IR case that `name` selects (empty: the first, or nullopt for a model without cases);
/// throws Error for an unknown name.
std::optional<ir::CaseId> find_case(const ir::Model& model, const std::string& name);

runtime::SolverOptions runtime_options(const SolveOptions& options);

/// `result` of `model` as the API's value, with its diagnostics (S7001, S7004, S7010, ...)
/// reported into a fresh engine over the model's sources.
Result to_result(const Model::Impl& model, const runtime::CaseResult& result,
                 const runtime::SolverOptions& options, bool joint_mechanics = true);

}  // namespace sinew
