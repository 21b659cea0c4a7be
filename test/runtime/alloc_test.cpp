// No heap allocation inside a Newton iteration after set-up: operator new is counted.
#include <atomic>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <new>

#include "runtime/generate.hpp"
#include "runtime/packed.hpp"
#include "runtime/solvers.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// The replacements below pair malloc with free; GCC, seeing an inlined `operator delete` call
// free() on memory from `operator new`, warns of a mismatch that is not there.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

// Every replaceable form, so that each allocation and its release go through one pair
// (malloc / free), also under AddressSanitizer.
namespace {
void* counted(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}
void* counted_aligned(std::size_t n, std::align_val_t a) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const auto align = static_cast<std::size_t>(a);
  return std::aligned_alloc(align, (n + align - 1) / align * align);
}
}  // namespace

void* operator new(std::size_t n) {
  if (void* p = counted(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = counted(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = counted_aligned(n, a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
  if (void* p = counted_aligned(n, a)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace sinew;

TEST_CASE("a Newton iteration allocates nothing", "[runtime][newton][alloc]") {
  runtime::generate::Options o;
  o.load = 5;
  const ir::Model ir_model = runtime::generate::mesh(6, 5, o);
  const runtime::Model model = runtime::lower(ir_model, ir::CaseId(0));
  runtime::NewtonSolver solver(model, runtime::SolverOptions{});
  int iterations = 0;
  long during = 0;
  for (;;) {
    const long before = g_allocations.load();
    const bool more = solver.iterate();
    during += g_allocations.load() - before;
    if (!more) break;
    ++iterations;
  }
  CHECK(iterations >= 3);
  CHECK(during == 0);
  // The counter works: the report's detail string and the like do allocate.
  const long before = g_allocations.load();
  // A direct call: a new-expression's allocation may be elided by the optimiser.
  void* probe = ::operator new(16);
  ::operator delete(probe);
  CHECK(g_allocations.load() == before + 1);
}
