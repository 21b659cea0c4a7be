// What the runs of one batch share so that a run which changes only numbers does not redo the
// work that numbers cannot change: each model file is read and parsed once (frontend::
// ParsedFile) and every run elaborates the kept tree with its own overrides; newton's set-up
// (pattern, ordering, symbolic factorisation) is built once per shape of a case and kept
// (runtime::SetupCache), so a run whose network differs (a topology variant) gets its own.
// Results are those of the per-run path exactly (test/batch/cache_test.cpp compares every row).
#pragma once
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "frontend/parsed.hpp"
#include "runtime/setup_cache.hpp"

namespace sinew::cli::batch {

class RunCache {
 public:
  explicit RunCache(bool keep_setups = true) : keep_setups_(keep_setups) {}

  /// `path` parsed as file number `id` of a run's sources; nullptr when it is to be compiled
  /// the usual way (unreadable, or its parse reported something). Thread-safe; the first call
  /// for a (path, id) parses, the others wait for it.
  std::shared_ptr<const frontend::ParsedFile> parsed(const std::string& path, support::FileId id);
  /// How many files are kept parsed (not those compiled the usual way): for tests.
  size_t kept();
  /// newton's set-ups by shape, shared by the batch's threads (immutable once built);
  /// nullptr when this cache keeps parses only (bench/batch's baseline of that path).
  runtime::SetupCache* setups() { return keep_setups_ ? &setups_ : nullptr; }

 private:
  std::mutex mutex_;
  /// nullptr entries too: a file that did not parse cleanly is not parsed again per run.
  std::map<std::pair<std::string, int32_t>, std::shared_ptr<const frontend::ParsedFile>> files_;
  bool keep_setups_;
  runtime::SetupCache setups_;
};

}  // namespace sinew::cli::batch
