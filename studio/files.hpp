// The files the studio may touch: those given on its command line (read and written) and the
// files they import (read only, as they were last seen imported). Every other path is refused.
// Paths are compared by their canonical form (engine::DocumentStore::key), so `a/../m.sinew`
// and a symlink to m.sinew are the same file, and `../../etc/passwd` is nothing given.
#pragma once
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "support/source.hpp"

namespace sinew::studio {

enum class Access { none, read, write };

class FileSet {
 public:
  /// `given`: the command line's files (kept in that order for the page's file list).
  explicit FileSet(const std::vector<std::string>& given);

  /// The canonical key of `path`, when the studio may read it (`write`: and write it).
  std::optional<std::string> allowed(const std::string& path, Access needed) const;
  Access access(const std::string& path) const;
  /// The given files, canonical, in command-line order.
  const std::vector<std::string>& given() const { return given_; }
  /// Every regular file that a compile read: the imports of a given file become readable.
  void note_imports(const support::SourceManager& sources);

 private:
  std::vector<std::string> given_;
  mutable std::mutex mutex_;  // imports_ grows while requests are served
  std::set<std::string> imports_;
};

}  // namespace sinew::studio
