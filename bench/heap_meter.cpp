#include "bench/heap_meter.hpp"

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>

#ifdef SINEW_HAVE_CHOLMOD
#include <SuiteSparse_config.h>
#endif

namespace {

// Each block carries its size in a header so that delete can subtract it; 16 bytes keeps the
// payload aligned for every fundamental type (max_align_t).
constexpr size_t kHeader = 16;
std::atomic<size_t> live{0};
std::atomic<size_t> peak{0};

void raise_peak(size_t now) {
  size_t old = peak.load(std::memory_order_relaxed);
  while (now > old && !peak.compare_exchange_weak(old, now, std::memory_order_relaxed)) {
  }
}

void* allocate_or_null(size_t size) {
  void* raw = std::malloc(size + kHeader);
  if (raw == nullptr) return nullptr;
  *static_cast<size_t*>(raw) = size;
  raise_peak(live.fetch_add(size, std::memory_order_relaxed) + size);
  return static_cast<char*>(raw) + kHeader;
}

void* allocate(size_t size) {
  void* p = allocate_or_null(size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

void release(void* p) noexcept {
  if (p == nullptr) return;
  void* raw = static_cast<char*>(p) - kHeader;
  live.fetch_sub(*static_cast<size_t*>(raw), std::memory_order_relaxed);
  std::free(raw);
}

#ifdef SINEW_HAVE_CHOLMOD
// CHOLMOD (newton's supernodal factorisation) allocates through SuiteSparse_config's malloc,
// not operator new: route it through the same accounting, so peak_heap_B includes its factor.
void* zeroed(size_t n, size_t size) {
  void* p = allocate_or_null(n * size);
  if (p != nullptr) std::memset(p, 0, n * size);
  return p;
}

void* reallocate(void* p, size_t size) {
  if (p == nullptr) return allocate_or_null(size);
  void* raw = static_cast<char*>(p) - kHeader;
  const size_t before = *static_cast<size_t*>(raw);
  void* moved = std::realloc(raw, size + kHeader);
  if (moved == nullptr) return nullptr;
  *static_cast<size_t*>(moved) = size;
  live.fetch_sub(before, std::memory_order_relaxed);
  raise_peak(live.fetch_add(size, std::memory_order_relaxed) + size);
  return static_cast<char*>(moved) + kHeader;
}

const bool hooked = [] {
  SuiteSparse_config.malloc_func = allocate_or_null;
  SuiteSparse_config.calloc_func = zeroed;
  SuiteSparse_config.realloc_func = reallocate;
  SuiteSparse_config.free_func = release;
  return true;
}();
#endif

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
