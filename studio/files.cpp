#include "studio/files.hpp"

#include <algorithm>
#include <filesystem>

#include "engine/documents.hpp"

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
  std::lock_guard lock(mutex_);
  return imports_.count(key) ? Access::read : Access::none;
}

std::optional<std::string> FileSet::allowed(const std::string& path, Access needed) const {
  const Access has = access(path);
  if (has == Access::none || (needed == Access::write && has != Access::write)) return std::nullopt;
  return engine::DocumentStore::key(path);
}

void FileSet::note_imports(const support::SourceManager& sources) {
  std::vector<std::string> found;
  for (size_t i = 0; i < sources.size(); ++i) {
    const std::string& path = sources.file(support::FileId{static_cast<int32_t>(i)}).path();
    std::error_code ec;
    if (fs::is_regular_file(path, ec)) found.push_back(engine::DocumentStore::key(path));
  }
  std::lock_guard lock(mutex_);
  imports_.insert(found.begin(), found.end());
}

}  // namespace sinew::studio
