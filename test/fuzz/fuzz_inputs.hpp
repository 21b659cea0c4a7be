// The two pipelines that the fuzzers drive and the replay test re-runs: text -> syntax tree,
// and text -> IR -> verify -> lint. Each call must return normally whatever the bytes are
// (no crash, no hang, no exception escaping); diagnostics are the only allowed outcome.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace sinew::fuzz {

/// Parses `text` as a .sinew file. Returns true when the parse reported no error.
bool parse_input(std::string_view text);

/// Compiles `text` (expansion limit kept small so a loop of 10^9 cannot time out the fuzzer),
/// then verifies and lints the IR when compilation succeeded. Returns true for a clean model.
bool compile_input(std::string_view text);

/// The whole pipeline as `sinew check` and `sinew run` go through it (engine/pipeline.hpp):
/// compile and verify, lint, then solve the first cases with both solvers under a small
/// iteration cap and report the results. Aborts when a converged case holds a non-finite
/// tension, length or position (a silent wrong answer). Returns true when it compiled clean.
bool pipeline_input(std::string_view text);

}  // namespace sinew::fuzz
