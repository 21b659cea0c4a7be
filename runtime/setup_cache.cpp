#include "runtime/setup_cache.hpp"

#include <algorithm>
#include <atomic>
#include <future>
#include <mutex>
#include <vector>

#include "runtime/newton_setup.hpp"

namespace sinew::runtime {
namespace {

using SetupPtr = std::shared_ptr<const NewtonSetup>;

/// A kept shape and its set-up, which may still be being built by the thread that made the
/// slot: the others wait on its future, not on the cache's lock.
struct Slot {
  Shape shape;
  std::shared_future<SetupPtr> setup;
};

}  // namespace

struct SetupCache::Impl {
  size_t capacity = 0;
  mutable std::mutex mutex;
  std::vector<std::shared_ptr<Slot>> kept;
  std::atomic<size_t> built{0}, reused{0};

  /// The slot of `shape`, or nullptr.
  std::shared_ptr<Slot> find(const Shape& shape) const {
    auto it = std::find_if(kept.begin(), kept.end(), [&](const auto& s) {
      return s->shape.hash == shape.hash && s->shape == shape;
    });
    return it == kept.end() ? nullptr : *it;
  }
};

SetupCache::SetupCache(size_t capacity) : impl_(std::make_unique<Impl>()) {
  impl_->capacity = capacity;
}

SetupCache::~SetupCache() = default;

std::shared_ptr<const NewtonSetup> SetupCache::setup(const Model& model, Factorization mode) {
  Shape shape = shape_of(model, mode);
  std::unique_lock<std::mutex> lock(impl_->mutex);
  if (const std::shared_ptr<Slot> slot = impl_->find(shape)) {
    lock.unlock();
    ++impl_->reused;
    return slot->setup.get();  // waits while its first asker builds it
  }
  if (impl_->kept.size() >= impl_->capacity) {  // full: serves this solve only
    lock.unlock();
    ++impl_->built;
    return build_setup(model, mode);
  }
  // Built outside the lock: threads solving other shapes (large models' symbolic analyses
  // take milliseconds) go on; one asking for this shape waits for this build.
  std::promise<SetupPtr> promise;
  auto slot = std::make_shared<Slot>(Slot{std::move(shape), promise.get_future().share()});
  impl_->kept.push_back(slot);
  lock.unlock();
  try {
    SetupPtr made = build_setup(model, mode);
    ++impl_->built;
    promise.set_value(made);
    return made;
  } catch (...) {
    lock.lock();  // not kept: a later asker builds it again
    std::erase(impl_->kept, slot);
    lock.unlock();
    promise.set_exception(std::current_exception());
    throw;
  }
}

size_t SetupCache::built() const { return impl_->built; }
size_t SetupCache::reused() const { return impl_->reused; }
size_t SetupCache::shapes() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->kept.size();
}

}  // namespace sinew::runtime
