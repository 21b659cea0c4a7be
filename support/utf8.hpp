// UTF-8 validity (RFC 3629), shared by the JSON writer and the renderers: JSON and SARIF must
// be UTF-8 whatever bytes a file name or a source line holds.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace sinew::support {

/// The length of the valid UTF-8 sequence at s[i], or 0 (no overlongs, no surrogates, nothing
/// above U+10FFFF, no truncated sequence).
size_t utf8_length(std::string_view s, size_t i);

/// `s` with each byte that is not part of a valid UTF-8 sequence replaced by U+FFFD.
std::string valid_utf8(std::string_view s);

}  // namespace sinew::support
