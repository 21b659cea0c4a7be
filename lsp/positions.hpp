// LSP positions are (line, character) with characters in UTF-16 code units; sinew's spans are
// byte offsets into UTF-8 text. And file URIs <-> paths.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "support/source.hpp"

namespace sinew::lsp {

struct Position {
  uint32_t line = 0;       ///< 0-based
  uint32_t character = 0;  ///< UTF-16 code units from the line's start
};

/// UTF-16 code units of UTF-8 `s` (a 4-byte sequence is a surrogate pair: 2; an invalid byte: 1).
uint32_t utf16_length(std::string_view s);

/// The position of byte `offset` of `file` (clamped to its end).
Position position_of(const support::SourceFile& file, uint32_t offset);

/// The byte offset of `p` in `text`: a line past the end is the end; a character past the
/// line's end is the line's end; one inside a surrogate pair is the character's start.
uint32_t offset_of(std::string_view text, Position p);

/// `file:///a%20b/c.sinew` -> `/a b/c.sinew`; empty for a URI that is not a local file.
std::string path_of_uri(std::string_view uri);
/// The file URI of an absolute path, percent-encoded.
std::string uri_of_path(std::string_view path);

}  // namespace sinew::lsp
