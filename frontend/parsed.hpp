// Compiling one file many times with other overrides (batch runs) without reading or
// parsing it again: the kept text and syntax tree of frontend::ParsedFile.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "frontend/compile.hpp"

namespace sinew::syntax {
struct File;
}

namespace sinew::frontend {

/// A main file read and parsed once, for many compiles that differ only in their overrides
/// (batch runs): each compile adds the kept text to its own SourceManager instead of reading
/// the file, and elaborates the kept tree instead of parsing it. Imported files are still
/// loaded and parsed by each compile. Immutable once made: share it between threads.
struct ParsedFile {
  std::string path;  ///< as given to parse_file, the SourceFile's path
  std::string text;  ///< as loaded (a byte-order mark removed)
  bool had_bom = false;
  support::FileId id;  ///< the FileId the tree's spans name
  std::shared_ptr<const syntax::File> tree;
};

/// Reads and parses `path` as the file numbered `id` of a SourceManager (so the caller's
/// compiles, which add `id` buffers before it, resolve the same spans). nullptr when the file
/// cannot be read or its parse reported anything: the caller compiles the usual way then, and
/// that compile reports it.
std::shared_ptr<const ParsedFile> parse_file(const std::string& path, support::FileId id);

/// compile_file(parsed.path) without reading or parsing: the same model and diagnostics.
/// When `sm` does not hold exactly parsed.id buffers, it is compile_file itself.
std::optional<ir::Model> compile_parsed(const ParsedFile& parsed, support::SourceManager& sm,
                                        support::DiagnosticEngine& diags,
                                        const CompileOptions& options = {});

}  // namespace sinew::frontend
