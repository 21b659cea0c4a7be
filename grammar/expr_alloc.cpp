// Storage for syntax::Expr: a netlist of a million lines holds millions of expressions, built
// once and freed together, so they are carved from 64 KiB chunks instead of one malloc each.
// Each chunk counts its live expressions (atomically: a tree may be freed on another thread)
// plus one while a thread still carves from it; whoever drops the count to zero frees it.
// Sanitizer builds use plain new/delete so that use-after-free stays visible.
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>

#include "grammar/syntax.hpp"

namespace sinew::syntax {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kChunked = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kChunked = false;
#else
constexpr bool kChunked = true;
#endif
#else
constexpr bool kChunked = true;
#endif

constexpr size_t kChunkBytes = size_t{1} << 16;

struct Chunk {
  std::atomic<int64_t> live{1};  ///< expressions in it, +1 while it is a thread's current chunk
};
constexpr size_t kHeader = (sizeof(Chunk) + alignof(Expr) - 1) / alignof(Expr) * alignof(Expr);

void release(Chunk* c) {
  if (c->live.fetch_sub(1, std::memory_order_acq_rel) == 1) {
    c->~Chunk();
    std::free(c);
  }
}

struct Carver {
  Chunk* chunk = nullptr;
  size_t used = 0;
  Carver() = default;
  Carver(const Carver&) = delete;
  Carver& operator=(const Carver&) = delete;
  ~Carver() {
    if (chunk) release(chunk);
  }
  void* carve(size_t size) {
    if (!chunk || used + size > kChunkBytes) {
      void* mem = std::aligned_alloc(kChunkBytes, kChunkBytes);
      if (!mem) throw std::bad_alloc();
      if (chunk) release(chunk);
      chunk = new (mem) Chunk();
      used = kHeader;
    }
    chunk->live.fetch_add(1, std::memory_order_relaxed);
    void* p = reinterpret_cast<char*>(chunk) + used;
    used += (size + alignof(Expr) - 1) / alignof(Expr) * alignof(Expr);
    return p;
  }
};

Carver& carver() {
  thread_local Carver c;
  return c;
}

}  // namespace

void* Expr::operator new(size_t size) {
  if (!kChunked || size != sizeof(Expr)) return ::operator new(size);
  return carver().carve(size);
}

void Expr::operator delete(void* p, size_t size) noexcept {
  if (!kChunked || size != sizeof(Expr)) {
    ::operator delete(p);
    return;
  }
  auto base = reinterpret_cast<uintptr_t>(p) & ~(uintptr_t{kChunkBytes} - 1);
  release(reinterpret_cast<Chunk*>(base));
}

}  // namespace sinew::syntax
