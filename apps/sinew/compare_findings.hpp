// A study's qualitative findings, as data: each a boolean expression over a comparison table
// (`T2(I, AC/BC) >= 2 * T1(I, AC/BC)`), read from a JSON file (`sinew compare --findings`), so
// the general command knows nothing of any one paper. The same expression evaluates on the
// simulated tensions or on the published ones (the check that a finding is the paper's).
// The expression language is in docs/cli.md ("Findings"). Units: N, %.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "apps/sinew/compare_table.hpp"

namespace sinew::cli::compare {

struct Expr;  // a parsed expression (compare_findings.cpp)

struct Finding {
  std::string id;                      ///< a short name: CSV column, JSON key
  std::string text;                    ///< what it says, in words
  std::string holds_text, value_text;  ///< the expressions as written (value: optional)
  std::shared_ptr<const Expr> holds, value;
  std::optional<bool> measured;  ///< the study's recorded status for sinew (not evaluated)
};

/// Where a findings file is wrong: byte offsets into its text (length 0: a whole-file error).
struct FindingsError {
  size_t offset = 0, length = 0;
  std::string message;
};

/// Parses a findings file: `{"sinew_findings_version": 1, "findings": [{"id", "text",
/// "holds", "value"?, "measured"?, "note"?}, ...]}`. Returns nullopt and the first error.
std::optional<std::vector<Finding>> parse_findings(std::string_view text, FindingsError& error);

/// The first (case, element) or case named by a finding that the reference table lacks, as an
/// error pointing into `text` (the file the findings came from); nullopt when all exist.
std::optional<FindingsError> check_names(const std::vector<Finding>& findings,
                                         const std::vector<ReferenceRow>& reference,
                                         std::string_view text);

enum class Values { simulated, published };

/// A finding on a table: whether it holds and its value expression; nullopt when a value it
/// needs is missing (an element not in a model, a case not solved, an undefined % change).
struct FindingResult {
  std::optional<bool> holds;
  std::optional<double> value;
};
FindingResult evaluate(const Finding& finding, const Table& table, Values values);

/// Evaluates every finding on `table` (simulated and published) into `table.findings`.
void add_findings(Table& table, const std::vector<Finding>& findings);

}  // namespace sinew::cli::compare
