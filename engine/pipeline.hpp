// The front half shared by run, check and ir: options -> CompileOptions, compile the file,
// verify the IR (and lint it, for check).
#pragma once
#include <optional>
#include <string>

#include "engine/session.hpp"
#include "frontend/compile.hpp"
#include "ir/model.hpp"
#include "lint/lint.hpp"
#include "runtime/solve.hpp"

namespace sinew::engine {

/// `--set` / `--variant` texts -> frontend overrides, each pointing into its own command-line
/// buffer. A text without `=` or with an empty name is reported (E0005); returns nullopt then.
std::optional<frontend::CompileOptions> compile_options(const CommonOptions& options,
                                                        Session& session);

/// The front half of every command that compiles one model: the -W flags become the
/// session's severity policy, --set / --variant the CompileOptions. nullopt when either was
/// malformed (reported).
std::optional<frontend::CompileOptions> command_options(const CommonOptions& options,
                                                        Session& session);

/// Compiles `path` and verifies the result. Returns nullopt when compiling reported an error
/// or the IR failed verification (internal errors are already reported).
std::optional<ir::Model> compile_and_verify(const std::string& path,
                                            const frontend::CompileOptions& options,
                                            Session& session);

/// Compiles a file already held by the session's sources (e.g. a string) and verifies it.
std::optional<ir::Model> compile_and_verify(support::FileId file,
                                            const frontend::CompileOptions& options,
                                            Session& session);

/// Solves case `which` (nullopt: the model as written) and reports what the result says at
/// the source: S7001-S7003 when unsolved, S7004 for unloaded nodes, S7010 / S7011 from the
/// solved geometry. The one solve step of every front end.
runtime::CaseResult solve_and_report(const ir::Model& model, std::optional<ir::CaseId> which,
                                     const runtime::SolverOptions& options,
                                     support::DiagnosticEngine& diags);

/// What solve_and_report reports about an already solved `result`.
void report_result(const ir::Model& model, const runtime::CaseResult& result,
                   const runtime::SolverOptions& options, support::DiagnosticEngine& diags);

/// The lint options for a model compiled with `options`: the stdlib folder as a library
/// folder (none when no stdlib folder was found).
lint::Options lint_options(const frontend::CompileOptions& options);

/// The solver settings of `options` for `solver` ("newton" or "relax").
runtime::SolverOptions solver_options(const CommonOptions& options, const std::string& solver);

}  // namespace sinew::engine
