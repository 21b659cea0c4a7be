#include "bench/heap_meter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {

// Each block carries its size in a header so that delete can subtract it; 16 bytes keeps the
// payload aligned for every fundamental type (max_align_t).
constexpr size_t kHeader = 16;
std::atomic<size_t> live{0};
std::atomic<size_t> peak{0};

void* allocate(size_t size) {
  void* raw = std::malloc(size + kHeader);
  if (raw == nullptr) throw std::bad_alloc();
  *static_cast<size_t*>(raw) = size;
  const size_t now = live.fetch_add(size, std::memory_order_relaxed) + size;
  size_t old = peak.load(std::memory_order_relaxed);
  while (now > old && !peak.compare_exchange_weak(old, now, std::memory_order_relaxed)) {
  }
  return static_cast<char*>(raw) + kHeader;
}

void release(void* p) noexcept {
  if (p == nullptr) return;
  void* raw = static_cast<char*>(p) - kHeader;
  live.fetch_sub(*static_cast<size_t*>(raw), std::memory_order_relaxed);
  std::free(raw);
}

}  // namespace

void* operator new(size_t size) { return allocate(size); }
void* operator new[](size_t size) { return allocate(size); }
void* operator new(size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](size_t size, const std::nothrow_t&) noexcept {
  return operator new(size, std::nothrow);
}
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, size_t) noexcept { release(p); }
void operator delete[](void* p, size_t) noexcept { release(p); }

namespace sinew::bench {

size_t heap_live_bytes() { return live.load(std::memory_order_relaxed); }
size_t heap_peak_bytes() { return peak.load(std::memory_order_relaxed); }
void reset_heap_peak() {
  peak.store(live.load(std::memory_order_relaxed), std::memory_order_relaxed);
}

}  // namespace sinew::bench
