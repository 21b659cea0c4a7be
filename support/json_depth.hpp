// A bound on the nesting of JSON read from a client (the language server, the studio). The
// parser itself is iterative, but copying, dumping or comparing a parsed value recurses once
// per level: 100 000 levels overflow the stack. Such a text is refused before it is parsed.
#pragma once
#include <cstddef>
#include <string_view>

namespace sinew::support {

/// The deepest nesting accepted: arrays and objects inside each other, the outermost counted.
inline constexpr size_t kMaxJsonDepth = 256;

/// Whether `text` nests arrays and objects more than `limit` levels deep. Brackets inside
/// strings do not count; the text need not be valid JSON (the parser judges that after).
bool json_too_deep(std::string_view text, size_t limit = kMaxJsonDepth);

}  // namespace sinew::support
