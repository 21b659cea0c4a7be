// A comparison table: published tensions (a reference CSV such as
// studies/extensor/paper_table.csv) beside the tensions of two solved models, per case and
// element, with % change, the difference from the reference and the mean absolute error per
// case. Pure functions of text and numbers: no compiling or solving here (compare.cpp does).
// Units: tensions in N, changes in %.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sinew::cli::compare {

/// One published row: `case,inputs,element,model1_N,model2_N,pct_change`.
struct ReferenceRow {
  std::string case_name;         ///< "I", "II", "III"
  std::string inputs;            ///< "EC=25 DI=25 PI=25": muscle forces of the case, N
  std::string element;           ///< "CD", or "AC/BC": Model 1's name / Model 2's name
  std::optional<double> model1;  ///< N, published Model 1 tension
  std::optional<double> model2;  ///< N, published Model 2 tension
  std::optional<double> pct;     ///< %, published change (blank where undefined)
  int line = 0;                  ///< 1-based line in the CSV (for messages)
};

struct ReferenceError {
  int line = 0;
  std::string message;
};

/// Parses the reference CSV: `#` comment lines, a header naming at least the six columns
/// above (any order), one row per line. Returns the rows, or the first error.
std::optional<std::vector<ReferenceRow>> parse_reference(std::string_view text,
                                                         ReferenceError& error);

/// "EC=25 DI=25 PI=25" -> {("EC", 25), ("DI", 25), ("PI", 25)} (N). nullopt when malformed.
std::optional<std::vector<std::pair<std::string, double>>> parse_inputs(std::string_view text);

/// The element names of a reference element: "AC/BC" -> ("AC", "BC"); "CD" -> ("CD", "CD").
std::pair<std::string, std::string> element_names(std::string_view element);

/// The tension (N) of the element called `name` in the given case of one model, or nullopt
/// when the model has no such element or the case did not reach equilibrium.
using TensionLookup =
    std::function<std::optional<double>(const std::string& case_name, const std::string& name)>;

struct Row {
  std::string case_name, element;        ///< as in the reference
  std::string name1, name2;              ///< element names looked up in model 1 / model 2
  std::optional<double> model1, model2;  ///< N, simulated
  std::optional<double> pct;             ///< %, simulated change (model1 != 0)
  std::optional<double> paper1, paper2, paper_pct;  ///< published
  std::optional<double> diff1, diff2;               ///< N, simulated - published
};

/// Per case: mean |simulated - published| (N) per model over the rows that have both, and the
/// topology effect: mean |% change| over the rows where it is defined, simulated and published.
struct CaseSummary {
  std::string case_name;
  std::optional<double> mae1, mae2;            ///< N
  std::optional<double> effect, paper_effect;  ///< %
  int rows = 0;
};

/// A finding of a study (compare_findings.hpp) evaluated on the table: on sinew's tensions and
/// on the published ones. nullopt: a value it needs is missing.
struct FindingRow {
  std::string id, text;
  std::optional<bool> holds, paper_holds;
  std::optional<double> value, paper_value;  ///< its `value` expression, if it has one
};

struct Table {
  std::vector<Row> rows;
  std::vector<CaseSummary> cases;    ///< in the reference's order of first appearance
  std::vector<FindingRow> findings;  ///< empty unless findings were given
  std::string model1_label = "Model 1", model2_label = "Model 2";
};

/// Builds the table: for each reference row, looks up both models' tensions.
Table build(const std::vector<ReferenceRow>& reference, const TensionLookup& model1,
            const TensionLookup& model2);

/// % change (b - a) / a * 100; nullopt when |a| is below 0.05 N (the paper's "undefined").
std::optional<double> percent_change(double a, double b);

std::string render_table(const Table& t);
std::string render_csv(const Table& t);
std::string render_json(const Table& t);

}  // namespace sinew::cli::compare
