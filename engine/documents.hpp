// Documents for editors (the language server, the coming studio): the buffers an editor has
// open, whose text stands in for the file on disk — for the document itself and for every
// `import` of it — and the one check of a document, the same as `sinew check`'s.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/session.hpp"
#include "frontend/compile.hpp"
#include "ir/model.hpp"
#include "runtime/solve.hpp"

namespace sinew::engine {

struct Document {
  std::string path;  ///< canonical (DocumentStore::key)
  std::string text;
  int64_t version = 0;
};

/// The open documents, by canonical path.
class DocumentStore {
 public:
  /// The key of `path`: its canonical form, or its lexical normal form when it has none.
  static std::string key(const std::string& path);

  /// Opens `path` (or replaces the buffer of an open one).
  void open(const std::string& path, std::string text, int64_t version);
  /// Replaces the text of an open document; false when `path` is not open.
  bool change(const std::string& path, std::string text, int64_t version);
  /// false when `path` was not open.
  bool close(const std::string& path);
  const Document* find(const std::string& path) const;
  const std::map<std::string, Document>& documents() const { return docs_; }

 private:
  std::map<std::string, Document> docs_;
};

/// Everything `sinew check` says about one document, with the sources its spans point into.
struct CheckedDocument {
  std::unique_ptr<Session> session;  ///< never null
  support::FileId file;              ///< the document; invalid when it could not be read
  std::optional<ir::Model> model;    ///< the verified IR, when it compiled
  std::vector<support::Diagnostic> diagnostics;  ///< in source order, suppressed ones left out
  std::vector<runtime::CaseResult> solved;       ///< solve_document's results, in case order
  std::vector<frontend::LetValue> let_values;    ///< each top-level `let`'s value (hover)
};

/// Compiles, verifies and lints `path` as `sinew check` does (under the nearest
/// `.sinew-lint.json`), reading every document open in `store` from its buffer. An internal
/// error is E0009 among the diagnostics, never an exception.
/// `overrides` are `--set` / `--variant` texts (`NAME=VALUE`) from the editor's settings;
/// a malformed one is E0005 and an unknown name E0311, in a `<command line>` buffer of the
/// document's session as on the command line.
struct Overrides {
  std::vector<std::string> sets, variants;
};
CheckedDocument check_document(const DocumentStore& store, const std::string& path,
                               const frontend::CompileOptions& options = {},
                               const Overrides& overrides = {});

/// Solves every case of a checked document that compiled without errors (the model as
/// written when it has no cases) as `sinew run` does, and adds what the solves report at the
/// source (S7001-S7004 at the worst node, S7010/S7011, S7005) to its diagnostics, in source
/// order. Returns how many cases were solved (0 when it did not compile or has errors).
size_t solve_document(CheckedDocument& doc, const runtime::SolverOptions& options = {});

}  // namespace sinew::engine
