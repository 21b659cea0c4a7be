// `sinew run --format csv --csv-table NAME` and `sinew batch --table NAME`: tidy tables, one row
// per converged case and entity (docs/cli.md, docs/batch.md). Units in the column names.
#pragma once
#include <string>
#include <string_view>
#include <variant>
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

/// One cell: empty (no such value), a number, a count, a flag or a text. Typed, so that a
/// batch writes the same values as CSV fields and as JSON.
using Cell = std::variant<std::monostate, double, long long, bool, std::string>;

/// The columns of table `name` after `case,solver` (comma-separated); empty for another name.
std::string_view csv_table_columns(std::string_view name);

/// The entity rows of table `name` for one converged case, cells in csv_table_columns() order.
std::vector<std::vector<Cell>> csv_table_rows(const ir::Model& model, const runtime::CaseResult& c,
                                              std::string_view name);

/// A cell as a CSV field (shortest round-trip numbers, RFC 4180 quoting).
std::string csv_cell(const Cell& cell);

}  // namespace sinew::cli
