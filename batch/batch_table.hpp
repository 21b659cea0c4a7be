// The batch table: one header, then one row per (run, case, reported element), or with
// `--table NAME` per (run, case, entity) of that tidy table (nodes, joints, ...). Two formats:
//   csv    line 1 `# sinew-batch {header JSON}`, line 2 the column names, then rows;
//   jsonl  line 1 the header JSON object, then one JSON object per row.
// Every row starts with its run number and ends with its run's row count, and each run's rows
// are written together, so a table can be read back run by run (resume, merge) and a run cut
// short is told from a whole one. Text fields never hold a newline.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "batch/batch_params.hpp"
#include "batch/batch_plan.hpp"
#include "report/csv_tables.hpp"

namespace sinew::cli::batch {

enum class Format { csv, jsonl };
std::string_view format_name(Format f);

/// One row. A converged case has one row per reported element; a case that did not converge
/// and a run that did not compile have one row with no element and a message.
struct Row {
  std::string case_name;          ///< empty when the run did not compile
  std::string element, kind;      ///< empty on a failure row
  std::optional<double> tension;  ///< N, + tension, - compression, 0 slack
  std::optional<bool> slack;
  bool converged = false;
  std::optional<double> residual;  ///< N, the case's largest residual force
  std::optional<int> iterations;
  std::string status;   ///< converged, max_iterations, ..., compile_error
  std::string message;  ///< the diagnostic of a failure, one line
  /// `--table NAME`: the entity's cells (Plan::table's columns); empty on a failure row.
  std::vector<Cell> cells;
};

/// The header line(s) of a table: the plan, its hash, the total number of runs, the shard.
std::string header_text(const Plan& plan, Format format, const Shard& shard);

/// The lines of one run.
std::string render_run(const Plan& plan, const RunKey& key, const std::vector<Row>& rows,
                       Format format);

/// A table read back. `groups` hold each run's lines as written, in file order.
struct RunGroup {
  size_t run = 0;
  std::string text;     ///< the run's lines, each ending in '\n'
  bool failed = false;  ///< any row's status is not `converged`
  size_t rows = 0;      ///< lines in `text`
};
struct Table {
  Format format = Format::csv;
  std::string plan_hash;
  size_t total_runs = 0;
  Shard shard;
  Plan plan;
  std::string header;  ///< the header line(s) as written
  std::vector<RunGroup> groups;
  size_t complete_bytes = 0;  ///< length of the header and the complete groups
  bool torn = false;          ///< the last line had no newline (an interrupted write)
  size_t dropped = 0;         ///< 1 when the last run was cut short (and is not in `groups`)
};

/// Parses `text` (a whole table file). On failure returns nullopt and says why in `why`.
/// Every row carries its run's row count (`run_rows`), so a last run with fewer rows (a write
/// cut short, a torn last line) is dropped; a cut run anywhere else is not a table.
std::optional<Table> read_table(const std::string& text, std::string& why);

}  // namespace sinew::cli::batch
