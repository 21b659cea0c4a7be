// Parsing of batch parameter axes (`--param`) and shard selections (`--shard`), each mistake a
// diagnostic that points into the option's text.
#pragma once
#include <optional>
#include <string_view>

#include "batch/batch_plan.hpp"
#include "support/diagnostics.hpp"

namespace sinew::cli::batch {

/// `NAME=VALUES`, where VALUES is one of
///   a list          `n=1,2,3`   `L=10mm,12.5mm`        (one unit for every value)
///   a range         `L=10mm:20mm:5`                     (5 values from 10 to 20 mm, ends included)
///   a distribution  `x=uniform(1,2)`  `E=normal(1000 MPa, 50 MPa)` (drawn --sample times)
/// `span` covers `text` in its source buffer (the command line or a spec file). Reports
/// E0020 and returns nullopt on a malformed value.
std::optional<ParamAxis> parse_param(std::string_view text, support::Span span,
                                     support::DiagnosticEngine& diags);

/// A number followed by an optional unit (`12.5mm`, `-3 N`, `1e9`); nullopt if `text` is not.
struct Quantity {
  double value = 0;
  std::string unit;
};
std::optional<Quantity> parse_quantity(std::string_view text);

struct Shard {
  size_t index = 0;  ///< K, 0-based (a Slurm array task id)
  size_t count = 1;  ///< N
  bool selects(size_t run) const { return run % count == index; }
};

/// `K/N` with 0 <= K < N; reports E0022 otherwise.
std::optional<Shard> parse_shard(std::string_view text, support::Span span,
                                 support::DiagnosticEngine& diags);

}  // namespace sinew::cli::batch
