// The plan of a batch: which files, which variant choices, which parameter values, and the
// order of its runs. A run is one (file, variant choices, parameter point); it solves every
// selected case. Runs are numbered 0..total()-1 in a fixed order (file, then variants with the
// last one fastest, then parameter grid with the last axis fastest, then sample index), so
// the number of a run names it everywhere: in the table, in --shard and in merge.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sinew::cli::batch {

inline constexpr int kBatchTableVersion = 2;  ///< 2: the run_rows column

enum class Dist { none, uniform, normal };

/// One axis of parameter values: a list (or range, expanded to a list) of values, or a
/// distribution drawn `Plan::samples` times. Values are in `unit`, the unit the user wrote.
struct ParamAxis {
  std::string name;
  std::string unit;            ///< "mm", "N", ... or "" for a bare number
  std::vector<double> values;  ///< list and range axes
  Dist dist = Dist::none;
  double a = 0, b = 0;  ///< uniform: [a, b); normal: mean a, standard deviation b
  bool sampled() const { return dist != Dist::none; }
  /// The table column: `L_mm`, or `n` for a bare number.
  std::string column() const { return unit.empty() ? name : name + "_" + unit; }
};

struct VariantAxis {
  std::string name;
  std::vector<std::string> choices;
};

struct FilePlan {
  std::string path;
  std::vector<VariantAxis> variants;  ///< the variants this file's runs enumerate
  /// 16 hex digits over the text of the file and of every file its default compile loaded
  /// (imports, the stdlib): part of the plan, so a table of an edited model is not resumed
  /// or merged with tables of the old one. Empty when the file could not be read.
  std::string digest;
};

struct Plan {
  std::vector<FilePlan> files;
  std::vector<ParamAxis> params;
  size_t samples = 0;  ///< points drawn from the sampled axes; 0 when none
  uint64_t seed = 0;
  std::vector<std::string> cases;  ///< cases to solve; empty: every case of the model
  std::vector<std::string> sets;   ///< fixed `--set NAME=VALUE` texts given to every run
  std::string solver = "newton";
  double threshold = 0.25;        ///< N (relax)
  double under_relaxation = 0.5;  ///< relax
  double tolerance = 1e-9;        ///< N (newton)
  int max_iterations = 0;
  size_t expansion_limit = 10'000'000;  ///< --expansion-limit (statements)
  size_t memory_limit_mib = 512;        ///< --memory-limit (MiB)
  /// `--table NAME`: a tidy table of `sinew run --csv-table NAME` (elements, nodes, joints,
  /// ...), one row per run, case and entity; empty: the tension table.
  std::string table;

  size_t param_points() const;
  size_t runs_of(size_t file) const;
  size_t total() const;
  /// Union of every file's variant names, in order of first appearance (the table's columns).
  std::vector<std::string> variant_columns() const;
};

/// What names a run: its number, file and values. `params` has one value per Plan::params.
struct RunKey {
  size_t run = 0;
  size_t file = 0;
  std::vector<std::pair<std::string, std::string>> variants;  ///< (variant, choice)
  std::vector<double> params;                                 ///< in each axis's unit
};

/// Precondition: run < plan.total().
RunKey run_key(const Plan& plan, size_t run);

/// `run 3 (file=a.sinew, topology=rhombus, L_mm=12.5)`, for messages.
std::string describe(const Plan& plan, const RunKey& key);

/// The `--set` text of a parameter value: `12.5 mm`, `3`.
std::string override_text(double value, const std::string& unit);

/// Value number `sample` of sampled axis `axis`: a pure function of the seed, the axis and the
/// sample number (a counter-based generator), so no thread or shard changes it.
double sample_value(const Plan& plan, size_t axis, size_t sample);

/// Canonical compact JSON of the plan (stored in each table's header) and back.
std::string plan_json(const Plan& plan);
std::optional<Plan> plan_from_json(const std::string& json);

/// 16 hex digits identifying the plan (and the sinew version that ran it).
std::string plan_hash(const Plan& plan);

/// Why a table written by plan `old` does not belong to `now`, for messages: a file whose
/// text (or an import's) changed, else a generic reason.
std::string plan_difference(const Plan& old, const Plan& now);

/// FNV-1a (64 bits) of `text` continuing from `h`: stable across runs and machines.
uint64_t fnv1a(std::string_view text, uint64_t h = 0xcbf29ce484222325ULL);

}  // namespace sinew::cli::batch
