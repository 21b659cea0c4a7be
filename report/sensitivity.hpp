// Sensitivities in the results (runtime/sensitivity.hpp computes them; `run --sensitivities`):
// the JSON array `sensitivities` of a solved case and a ranked table section. Each derivative
// is in its output's unit per its parameter's internal unit (`unit`, e.g. N/N, mm/rad).
#pragma once
#include <string>

#include "runtime/solve.hpp"
#include "support/json_writer.hpp"

namespace sinew::cli {

/// How many parameters the table lists per output.
inline constexpr size_t kRankedPerOutput = 3;

/// `sensitivities` (docs/cli.md): objects output, parameter, unit, derivative, elasticity
/// (null when missing) and `reason` when the derivative is null; `sensitivities_note` when
/// none could be computed.
void json_sensitivities(support::JsonWriter& w, const runtime::SensitivityReport& s);

/// "sensitivities": per output, the kRankedPerOutput parameters with the largest
/// |elasticity| (rows without one, by |derivative * p|, which ranks the same within an output
/// whose value is not 0), or the note saying why there are none.
std::string sensitivity_table(const runtime::SensitivityReport& s);

}  // namespace sinew::cli
