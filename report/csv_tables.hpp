// `sinew run --format csv --csv-table NAME`: tidy CSV tables, one row per converged case and
// entity, with the case and solver first (docs/cli.md). Units in the column names.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "ir/model.hpp"
#include "runtime/solve.hpp"

namespace sinew::cli {

/// The names `--csv-table` takes: elements (the default CSV), nodes, joints, moment_arms,
/// joint_torques, wraps.
const std::vector<std::string>& csv_table_names();

/// Table `name` (one of csv_table_names()) for every converged case.
std::string render_csv_table(const ir::Model& model, const std::vector<runtime::CaseResult>& cases,
                             std::string_view name);

}  // namespace sinew::cli
