#include "batch/run_cache.hpp"

namespace sinew::cli::batch {

std::shared_ptr<const frontend::ParsedFile> RunCache::parsed(const std::string& path,
                                                             support::FileId id) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto [it, fresh] = files_.try_emplace({path, id.value});
  if (fresh) it->second = frontend::parse_file(path, id);
  return it->second;
}

size_t RunCache::kept() {
  std::lock_guard<std::mutex> lock(mutex_);
  size_t n = 0;
  for (const auto& entry : files_) n += entry.second != nullptr;
  return n;
}

}  // namespace sinew::cli::batch
