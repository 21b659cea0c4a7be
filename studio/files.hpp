// The files the studio may touch: those given on its command line (read and written) and the
// `.sinew` files that they, as they are on disk, import (read only). Every other path is
// refused: a request's own text cannot make a file readable (`import "/etc/passwd"` in the
// text of a check), nor can an import that is not a `.sinew` file. Paths are compared by their
// canonical form (engine::DocumentStore::key), so `a/../m.sinew` and a symlink to m.sinew are
// the same file, and `../../etc/passwd` is nothing given.
#pragma once
#include <optional>
#include <string>
#include <vector>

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

 private:
  /// Whether `key` (canonical, a `.sinew` file) is read by a check of a given `.sinew` file
  /// as it is on disk now (its imports, theirs, stdlib modules).
  bool imported(const std::string& key) const;

  std::vector<std::string> given_;
};

}  // namespace sinew::studio
