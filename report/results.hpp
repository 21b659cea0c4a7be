// Rendering solved cases as a table (for people), CSV (for spreadsheets) or JSON (CLI.md's
// `sinew_result_version` 1 schema). Pure functions of the IR and the runtime's CaseResults.
#pragma once
#include <string>
#include <vector>

#include "ir/model.hpp"
#include "runtime/solve.hpp"

namespace sinew::cli {

inline constexpr int kResultJsonVersion = 1;

/// Elements to list: `model.reports` when it names any, else every element, in id order.
std::vector<ir::ElementId> reported_elements(const ir::Model& model);

/// Aligned text, units in the headers. A case that did not converge gets one line saying so
/// and no tensions.
std::string render_table(const ir::Model& model, const std::vector<runtime::CaseResult>& cases);

/// One header line, then one row per reported element of each converged case.
std::string render_csv(const ir::Model& model, const std::vector<runtime::CaseResult>& cases);

/// CLI.md's schema, plus `status`, `wraps` and `surfaces`. A case that did not converge has
/// `"converged": false` and empty `elements` and `nodes`.
std::string render_json(const ir::Model& model, const std::vector<runtime::CaseResult>& cases);

std::string_view solver_name(runtime::SolverKind k);
std::string_view status_name(runtime::Status s);

}  // namespace sinew::cli
