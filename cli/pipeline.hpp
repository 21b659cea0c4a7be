// The front half shared by run, check and ir: options -> CompileOptions, compile the file,
// verify the IR (and lint it, for check).
#pragma once
#include <optional>
#include <string>

#include "cli/session.hpp"
#include "frontend/compile.hpp"
#include "ir/model.hpp"
#include "runtime/solve.hpp"

namespace sinew::cli {

/// `--set` / `--variant` texts -> frontend overrides, each pointing into its own command-line
/// buffer. A text without `=` or with an empty name is reported (E0005); returns nullopt then.
std::optional<frontend::CompileOptions> compile_options(const CommonOptions& options,
                                                        Session& session);

/// Compiles `path` and verifies the result. Returns nullopt when compiling reported an error
/// or the IR failed verification (internal errors are already reported).
std::optional<ir::Model> compile_and_verify(const std::string& path,
                                            const frontend::CompileOptions& options,
                                            Session& session);

/// The solver settings of `options` for `solver` ("newton" or "relax").
runtime::SolverOptions solver_options(const CommonOptions& options, const std::string& solver);

}  // namespace sinew::cli
