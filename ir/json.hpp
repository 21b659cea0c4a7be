// The IR as JSON for other programs (`sinew ir --format json`), schema "sinew_ir_version": 1.
// Every field of ir/model.hpp appears, with its unit in the key where it has one.
#pragma once
#include <string>

#include "ir/model.hpp"
#include "support/source.hpp"

namespace sinew::ir {

inline constexpr int kIrJsonVersion = 1;

/// Renders `model` (ids are array positions; references are ids or null). With `sources`,
/// provenance spans also carry file, line and column (1-based, code points).
std::string to_json(const Model& model, const support::SourceManager* sources = nullptr);

}  // namespace sinew::ir
