// Results go to stdout or to `-o FILE`, written whole or not at all: the text goes to a
// temporary file beside FILE, which is then renamed over it.
#pragma once
#include <string>

#include "cli/session.hpp"

namespace sinew::cli {

/// Writes `text` to stdout (`path` empty or "-") or atomically to `path`. A failure is
/// reported as E0006 and leaves no partial file; returns false then.
bool write_output(const std::string& text, const std::string& path, Session& session);

}  // namespace sinew::cli
