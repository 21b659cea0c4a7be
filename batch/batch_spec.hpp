// A batch described in a JSON file (`sinew batch --spec FILE`), read with nlohmann-json:
//   {"files": ["rhombus.sinew"], "params": {"L": "40mm:50mm:3", "n": [1, 2]},
//    "variants": "all" | {"topology": "all" | ["a", "b"]}, "sets": {"k": "2 N/mm"},
//    "cases": ["I"], "sample": 100, "seed": 7, "solver": "newton", "threshold_N": 0.25,
//    "under_relaxation": 0.5, "max_iterations": 0, "format": "csv", "output": "out.csv",
//    "jobs": 2, "shard": "0/4", "table": "nodes"}
// Every key is optional. Relative file paths are read from the spec file's folder.
#pragma once
#include <optional>
#include <string>

#include "batch/batch_planner.hpp"

namespace sinew::cli::batch {

/// Settings that are not part of the plan.
struct SpecSettings {
  std::optional<std::string> format, output, shard;
  std::optional<std::string> table;  ///< a `run --csv-table` name (`--table`)
  std::optional<unsigned> jobs;
};

/// Adds the spec's files, params, variants, sets and cases to `req` and sets its scalars;
/// reports E0021 (or E0001.. for the file itself) and returns false on a mistake.
bool read_spec(const std::string& path, Session& session, Request& req, SpecSettings& settings);

}  // namespace sinew::cli::batch
