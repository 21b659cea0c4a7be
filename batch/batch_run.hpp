// One run of a batch: compile the file with the run's variant choices and parameter values,
// solve the selected cases, and turn the outcome into table rows. Each run has its own
// Session, so runs share nothing and may execute on any thread in any order.
#pragma once
#include <string>
#include <vector>

#include "batch/batch_plan.hpp"
#include "batch/batch_table.hpp"
#include "batch/run_cache.hpp"
#include "engine/session.hpp"
#include "report/engine_names.hpp"

namespace sinew::cli::batch {

struct RunOutcome {
  std::vector<Row> rows;  ///< at least one
  bool failed = false;    ///< a compile error, an unknown case or a case not solved
  std::string summary;    ///< one line for stderr when it failed: `compile_error: E0206 ...`
};

/// The first diagnostic of `severity` in `session`, on one line as `E0206 file:line:col:
/// message`: the reason a batch run or a compare sample failed, for its row and for stderr.
std::string first_diagnostic(Session& session,
                             support::Severity severity = support::Severity::error);

/// Executes run `key` of `plan`. Never throws: an exception becomes an `internal_error` row.
/// With `cache` (shared by the plan's runs, any thread) the model file is not read or parsed
/// again and newton's set-up is reused for every case of a shape it has seen; the rows are
/// the same either way (nullptr: the per-run path, for tests to compare).
RunOutcome execute_run(const Plan& plan, const RunKey& key, RunCache* cache = nullptr);

}  // namespace sinew::cli::batch
