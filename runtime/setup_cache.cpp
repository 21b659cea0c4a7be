#include "runtime/setup_cache.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <vector>

#include "runtime/newton_setup.hpp"

namespace sinew::runtime {

struct SetupCache::Impl {
  size_t capacity = 0;
  mutable std::mutex mutex;
  std::vector<std::shared_ptr<const NewtonSetup>> kept;
  std::atomic<size_t> built{0}, reused{0};
};

SetupCache::SetupCache(size_t capacity) : impl_(std::make_unique<Impl>()) {
  impl_->capacity = capacity;
}

SetupCache::~SetupCache() = default;

std::shared_ptr<const NewtonSetup> SetupCache::setup(const Model& model, Factorization mode) {
  const Shape shape = shape_of(model, mode);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto it = std::find_if(impl_->kept.begin(), impl_->kept.end(), [&](const auto& s) {
    return s->shape.hash == shape.hash && s->shape == shape;
  });
  if (it != impl_->kept.end()) {
    ++impl_->reused;
    return *it;
  }
  // Built under the lock: a second thread asking for the same shape waits for it rather than
  // building it again (a build is tens of microseconds on the extensor's 23 nodes).
  std::shared_ptr<const NewtonSetup> made = build_setup(model, mode);
  ++impl_->built;
  if (impl_->kept.size() < impl_->capacity) impl_->kept.push_back(made);
  return made;
}

size_t SetupCache::built() const { return impl_->built; }
size_t SetupCache::reused() const { return impl_->reused; }
size_t SetupCache::shapes() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->kept.size();
}

}  // namespace sinew::runtime
