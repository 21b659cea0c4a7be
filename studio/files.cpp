#include "studio/files.hpp"

#include <algorithm>
#include <filesystem>

#include "engine/documents.hpp"
#include "engine/session.hpp"

namespace sinew::studio {
namespace fs = std::filesystem;

FileSet::FileSet(const std::vector<std::string>& given) {
  for (const auto& path : given) {
    std::string key = engine::DocumentStore::key(path);
    if (std::find(given_.begin(), given_.end(), key) == given_.end()) given_.push_back(key);
  }
}

Access FileSet::access(const std::string& path) const {
  if (path.empty()) return Access::none;
  const std::string key = engine::DocumentStore::key(path);
  if (std::find(given_.begin(), given_.end(), key) != given_.end()) return Access::write;
  if (fs::path(key).extension() != ".sinew") return Access::none;
  return imported(key) ? Access::read : Access::none;
}

std::optional<std::string> FileSet::allowed(const std::string& path, Access needed) const {
  const Access has = access(path);
  if (has == Access::none || (needed == Access::write && has != Access::write)) return std::nullopt;
  return engine::DocumentStore::key(path);
}

// Computed at each read of a file not given (rare: the page reads given files), so that it
// follows the files on disk, never a request's text.
bool FileSet::imported(const std::string& key) const {
  const engine::DocumentStore nothing_open;
  for (const auto& given : given_) {
    if (fs::path(given).extension() != ".sinew") continue;  // a reference table (.csv)
    const engine::CheckedDocument doc = engine::check_document(nothing_open, given);
    const support::SourceManager& sm = doc.session->sources();
    for (size_t i = 0; i < sm.size(); ++i) {
      const std::string& path = sm.file(support::FileId{static_cast<int32_t>(i)}).path();
      std::error_code ec;
      if (fs::is_regular_file(path, ec) && engine::DocumentStore::key(path) == key) return true;
    }
  }
  return false;
}

}  // namespace sinew::studio
