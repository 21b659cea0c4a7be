// No heap allocation inside a Newton iteration after set-up: operator new is counted, and
// (outside the sanitizers, which own malloc) every malloc, calloc, realloc and aligned
// allocation of the process too — Eigen's temporaries and C libraries allocate there.
#include <Eigen/Core>
#include <atomic>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <new>
#include <vector>

#include "runtime/generate.hpp"
#include "runtime/packed.hpp"
#include "runtime/solvers.hpp"

#ifdef SINEW_HAVE_CHOLMOD
#include <SuiteSparse_config.h>
#endif

namespace {
std::atomic<long> g_allocations{0};
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SINEW_COUNT_MALLOC 0
#else
#define SINEW_COUNT_MALLOC 1
// glibc's own entry points, under the interposed names below.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t align, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(align, n);
}
void* memalign(std::size_t align, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(align, n);
}
int posix_memalign(void** out, std::size_t align, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  *out = __libc_memalign(align, n);
  return *out ? 0 : 12;  // ENOMEM
}
void free(void* p) { __libc_free(p); }
}
#endif

// The replacements below pair malloc with free; GCC, seeing an inlined `operator delete` call
// free() on memory from `operator new`, warns of a mismatch that is not there.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

// Every replaceable form, so that each allocation and its release go through one pair
// (malloc / free), also under AddressSanitizer.
namespace {
// Counted once: by malloc itself where it is interposed.
void* counted(std::size_t n) {
  if (!SINEW_COUNT_MALLOC) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}
void* counted_aligned(std::size_t n, std::align_val_t a) {
  if (!SINEW_COUNT_MALLOC) g_allocations.fetch_add(1, std::memory_order_relaxed);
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

namespace {

/// Iterates a newton solver of a side x side mesh to the end; returns the allocations made
/// inside each call of iterate() (CHECKs that there were a few iterations).
std::vector<long> allocations_per_iteration(runtime::Factorization factorization, int side) {
  runtime::generate::Options o;
  o.load = 5;
  const ir::Model ir_model = runtime::generate::mesh(side, side - 1, o);
  const runtime::Model model = runtime::lower(ir_model, ir::CaseId(0));
  runtime::SolverOptions options;
  options.factorization = factorization;
  const long before_setup = g_allocations.load();
  runtime::NewtonSolver solver(model, options);
  CHECK(g_allocations.load() > before_setup);  // set-up allocates, and the counter sees it
  std::vector<long> counts;
  for (;;) {
    const long before = g_allocations.load();
    const bool more = solver.iterate();
    counts.push_back(g_allocations.load() - before);
    if (!more) break;
  }
  CHECK(counts.size() >= 4);
  return counts;
}

long sum(const std::vector<long>& v) {
  long total = 0;
  for (long x : v) total += x;
  return total;
}

}  // namespace

TEST_CASE("a Newton iteration allocates nothing", "[runtime][newton][alloc]") {
  for (int side : {6, 12}) {
    const std::vector<long> counts =
        allocations_per_iteration(runtime::Factorization::simplicial, side);
    INFO("side " << side << ": " << Catch::Detail::stringify(counts));
    CHECK(sum(counts) == 0);
  }
  // The counter works: the report's detail string and the like do allocate.
  const long before = g_allocations.load();
  // A direct call: a new-expression's allocation may be elided by the optimiser.
  void* probe = ::operator new(16);
  ::operator delete(probe);
  CHECK(g_allocations.load() == before + 1);
  if (SINEW_COUNT_MALLOC) {  // and malloc's are seen (an Eigen temporary goes there)
    void* volatile raw = std::malloc(24);
    std::free(raw);
    CHECK(g_allocations.load() == before + 2);
    Eigen::VectorXd copy = Eigen::VectorXd::Ones(8);
    CHECK(g_allocations.load() == before + 3);
  }
}

#ifdef SINEW_HAVE_CHOLMOD
namespace {
// CHOLMOD allocates through SuiteSparse_config (malloc, not operator new): count those too.
void* counted_calloc(std::size_t n, std::size_t size) {
  if (!SINEW_COUNT_MALLOC) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::calloc(n, size);
}
void* counted_realloc(void* p, std::size_t n) {
  if (!SINEW_COUNT_MALLOC) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::realloc(p, n);
}
}  // namespace

// CHOLMOD 5.12's supernodal factorisation allocates and frees one dense update block (2
// malloc calls) inside every call, and its API gives no way to pass one in; its first
// factorisation and solve also allocate the workspace they keep. So this path is not
// allocation-free: what is checked is that, after the first iteration, an iteration makes
// exactly those 2 allocations per factorisation (one factorisation per iteration on these
// meshes), whatever the size -- nothing per element or per node.
TEST_CASE("a Newton iteration on CHOLMOD's supernodal factor allocates one block",
          "[runtime][newton][alloc]") {
  SuiteSparse_config.malloc_func = counted;
  SuiteSparse_config.calloc_func = counted_calloc;
  SuiteSparse_config.realloc_func = counted_realloc;
  SuiteSparse_config.free_func = std::free;
  for (int side : {6, 12}) {
    const std::vector<long> counts =
        allocations_per_iteration(runtime::Factorization::supernodal, side);
    INFO("side " << side);
    CHECK(counts.front() > 0);  // the first factorisation and solve: workspace
    for (size_t k = 1; k + 1 < counts.size(); ++k) CHECK(counts[k] == 2);
    CHECK(counts.back() == 0);  // the call that finds the residual below tolerance
  }
}
#endif
