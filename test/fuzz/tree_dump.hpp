// The syntax tree and the diagnostics of a parse, as text: every field and span, so that two
// parses can be compared exactly (the hand-written scanner of plain netlist lines against the
// PEGTL grammar: test/grammar/fast_path_test.cpp, fuzz_fast_path and the replay test).
#pragma once
#include <string>
#include <string_view>

namespace sinew::fuzz {

/// Parses `text` (as `t.sinew`) with the grammar's fast path on or off and dumps the result.
std::string parse_dump(std::string_view text, bool fast_path);

/// Empty when both parses of `text` agree; otherwise both dumps, for the report.
std::string fast_path_mismatch(std::string_view text);

}  // namespace sinew::fuzz
