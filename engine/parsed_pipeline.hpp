// The pipeline's compile step from a file read and parsed once (frontend/parsed.hpp): what
// batch runs use so that a run changing only numbers does not read or parse its file again.
#pragma once
#include <optional>

#include "engine/session.hpp"
#include "frontend/parsed.hpp"
#include "ir/model.hpp"

namespace sinew::engine {

/// compile_and_verify(parsed.path) from a file read and parsed once (frontend::ParsedFile).
std::optional<ir::Model> compile_and_verify(const frontend::ParsedFile& parsed,
                                            const frontend::CompileOptions& options,
                                            Session& session);

}  // namespace sinew::engine
