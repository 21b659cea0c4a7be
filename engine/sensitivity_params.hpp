// A model's `param`s as sensitivity parameters (runtime/sensitivity.hpp): each perturbation
// compiles the model again with the param at value +/- step and lowers the same case. The
// derivative then comes from the residual of that model at the fixed equilibrium (no
// re-solve), so it is still one factorisation for every parameter. Internal units (mm, N,
// rad, N/mm^2, a pure number): a param written in degrees is differentiated per radian.
#pragma once
#include <functional>
#include <optional>
#include <string>

#include "frontend/compile.hpp"
#include "ir/model.hpp"
#include "runtime/sensitivity.hpp"

namespace sinew::engine {

class Session;

/// The model compiled again with param `name` set to `value_text` ("12.5 mm"), verified;
/// nullopt when it does not compile or verify (then `why` says so in one line).
using Recompile = std::function<std::optional<ir::Model>(
    const std::string& name, const std::string& value_text, std::string& why)>;

/// Recompiles the file `path` with `options` (its other --set / --variant overrides kept),
/// loading it into `session`'s sources and reporting into a private diagnostics engine.
Recompile file_recompiler(const std::string& path, const frontend::CompileOptions& options,
                          Session& session);

/// The params `model` uses, each through `recompile`, for case `which`.
std::vector<runtime::SensitivityParameter> param_parameters(const ir::Model& model,
                                                            std::optional<ir::CaseId> which,
                                                            Recompile recompile);

/// Every sensitivity of solved case `result` (`which` of `model`): the inputs
/// (runtime::input_parameters) and, with `recompile`, the params.
runtime::SensitivityReport case_sensitivities(const ir::Model& model,
                                              std::optional<ir::CaseId> which,
                                              const runtime::CaseResult& result,
                                              const Recompile& recompile);

}  // namespace sinew::engine
