// `sinew fmt`'s layout: the canonical text of a file that parses, with the same statements on
// the same lines (blank runs aside) and the same tokens in the same order, only the blanks
// between them changed. docs/language.md ("Layout") states the rules.
#pragma once
#include <string>
#include <string_view>

namespace sinew::grammar {

/// The canonical layout of `text`, which must parse (a file with syntax errors is the caller's
/// to refuse: its tokens are not what the grammar reads). Idempotent: format(format(t)) ==
/// format(t). Lines end in "\n"; the result ends in one newline unless it is empty.
std::string format_source(std::string_view text);

}  // namespace sinew::grammar
