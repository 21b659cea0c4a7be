// `sinew fmt` (and the language server's formatting): the canonical layout of a model file
// (grammar/format.hpp), checked before anyone writes it: the file must parse, and the laid
// out text must mean what the original meant — the same verified IR and the same diagnostics.
#pragma once
#include <optional>
#include <string>

#include "engine/session.hpp"
#include "frontend/compile.hpp"

namespace sinew::engine {

/// The canonical layout of `file` (held by `session`). nullopt, with the reason reported to
/// the session, when the file does not parse (its syntax errors) or when the layout would
/// change what the file means (E0009: a bug in sinew; nothing may be written then).
std::optional<std::string> format_file(support::FileId file, Session& session,
                                       const frontend::CompileOptions& options = {});

}  // namespace sinew::engine
