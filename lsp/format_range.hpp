// Range formatting: `sinew fmt`'s layout applied to some lines only. The layout keeps every
// non-blank line as one line, in order, and collapses blank runs (grammar/format.hpp), so the
// laid out text's non-blank lines pair with the original's one to one.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sinew::support {
class SourceFile;
}

namespace sinew::lsp {

struct TextEdit {
  uint32_t begin = 0, end = 0;  ///< byte offsets in the original text
  std::string text;
};

/// The edits that lay out lines [first_line, last_line] (0-based, inclusive) of `original` as
/// they are in `laid_out` (its whole-file layout): each non-blank line that differs replaced
/// (its line ending kept), and each blank run wholly inside the lines collapsed as the layout
/// does. nullopt when the two texts do not pair (not a layout of `original`).
/// `sinew fmt`'s layout of a buffer (verified as `sinew fmt` verifies it), in a session of its
/// own so the document's analysis is untouched; nullopt when it does not parse.
std::optional<std::string> laid_out(const support::SourceFile& file);

std::optional<std::vector<TextEdit>> range_edits(std::string_view original,
                                                 std::string_view laid_out, uint32_t first_line,
                                                 uint32_t last_line);

}  // namespace sinew::lsp
