// What an editor asks of a checked document: the names its files define (an outline, with
// nesting), where an identifier is defined and where it occurs, and what a name is. Built
// from the syntax trees of the document and of the files it imports (transitively), and from
// the document's verified IR for values. Uses are resolved by the language's scopes on the
// syntax trees (engine/name_uses.hpp): two loops' `i` are two names, `radial.M` is the `M` of
// `radial`'s submodel. Occurrences are the older lexical scan, for names defined nowhere.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/documents.hpp"

namespace sinew::syntax {
struct File;
}

namespace sinew::engine {

enum class NameKind {
  node,
  element,
  surface,
  let,
  param,
  variant,
  submodel,
  port,       ///< a submodel's port
  parameter,  ///< a submodel's parameter
  instance,
  mirror,
  case_block,
  loop_variable,
};
std::string_view to_string(NameKind k);

struct NameDef {
  std::string name;     ///< the identifier defined (`J` for `J[i] = JOINT ...`)
  std::string written;  ///< the target as written (`J[i]`), else the name
  NameKind kind = NameKind::node;
  std::string head;               ///< the kind word (`JOINT`, `TENDON`; an instance's submodel)
  support::Span name_span;        ///< the identifier
  support::Span stmt_span;        ///< the statement (a block: its header)
  support::Span full_span;        ///< to a block's closing `}`
  std::vector<NameDef> children;  ///< defined inside a submodel, case, loop or `if`
};

struct IndexedFile {
  support::FileId file;
  std::vector<NameDef> defs;         ///< top level, in order; blocks nest
  std::vector<std::string> imports;  ///< canonical paths, as the frontend resolves them
};

struct NameUse {
  support::Span span;            ///< the identifier where it is used
  const NameDef* def = nullptr;  ///< what it names
};

class DocumentIndex {
 public:
  /// Parses the document of `checked` and, transitively, what it imports (read through the
  /// checked session's sources, so open buffers win over the disk).
  DocumentIndex(CheckedDocument& checked, const frontend::CompileOptions& options = {});
  ~DocumentIndex();

  /// files()[0] is the document (empty when it could not be read).
  const std::vector<IndexedFile>& files() const { return files_; }
  /// Definitions of identifier `name`, the document's first, then its imports'.
  std::vector<const NameDef*> find(std::string_view name) const;
  /// Every definition, flattened (completion).
  std::vector<const NameDef*> all() const;
  /// Every identifier `name` in the indexed files outside comments, strings and `/FLAG`s.
  std::vector<support::Span> occurrences(std::string_view name) const;
  /// What the identifier at byte `offset` of `file` names: the definition it is, else what
  /// the use there resolves to; empty when it is neither (a keyword, an unknown name).
  std::vector<const NameDef*> defs_at(support::FileId file, uint32_t offset) const;
  /// `def`'s name and every use that resolves to it, in file and byte order; with the other
  /// definitions a use of it may also name (the same instance made in two branches).
  std::vector<support::Span> references(const NameDef& def) const;
  /// The hover text (Markdown) of `def`: what it is, its value from the IR where it has one,
  /// its statement and where it is defined.
  std::string describe(const NameDef& def, std::string_view written_at_use = {}) const;

 private:
  void index_file(support::FileId file, const frontend::CompileOptions& options);
  const CheckedDocument& checked_;
  std::vector<IndexedFile> files_;
  std::vector<std::unique_ptr<syntax::File>> trees_;  ///< parallel to files_
  std::vector<NameUse> uses_;
};

/// The identifier (byte range [first, second)) that `offset` of `text` is in or just after.
std::optional<std::pair<uint32_t, uint32_t>> identifier_at(std::string_view text, uint32_t offset);

/// The name written around the identifier [begin, end): with `[int]` and `.member` suffixes
/// and the prefixes it is a member of (`radial.M`, `J[3]`), as the IR names entities.
std::string written_name_at(std::string_view text, uint32_t begin, uint32_t end);

}  // namespace sinew::engine
