// The solver loop makes no heap allocation after set-up (issue 7). The global operator new of
// this test binary counts allocations while `counting` is on; the Newton solver's set-up (the
// constructor) may allocate, its iterations may not; relax allocates the same whatever the
// number of iterations it runs, so its loop allocates nothing.
#include <atomic>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <new>

#include "runtime/generate.hpp"
#include "runtime/packed.hpp"
#include "runtime/solvers.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

void* counted(size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}

/// Allocations made by `f`.
template <class F>
long allocations_in(F&& f) {
  allocations = 0;
  counting = true;
  f();
  counting = false;
  return allocations.load();
}
}  // namespace

// Every replaceable form, so that each allocation and its release go through one pair
// (malloc / free); a form left to the runtime (ASan's own) would be freed here by free().
void* operator new(size_t size) { return counted(size); }
void* operator new[](size_t size) { return counted(size); }
void* operator new(size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](size_t size, const std::nothrow_t& t) noexcept { return operator new(size, t); }
void* operator new(size_t size, std::align_val_t a) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1);
  const auto align = static_cast<size_t>(a);
  if (void* p = std::aligned_alloc(align, (size + align - 1) / align * align)) return p;
  throw std::bad_alloc();
}
void* operator new[](size_t size, std::align_val_t a) { return operator new(size, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t, std::align_val_t) noexcept { std::free(p); }

using namespace sinew;

namespace {
ir::Model loaded_mesh() {
  runtime::generate::Options o;
  o.prestretch = 0.01;
  return runtime::generate::mesh(12, 12, o);
}
}  // namespace

TEST_CASE("the counter sees allocations", "[hostile][alloc]") {
  // Guards the test itself: if operator new were not replaced, every check below would pass.
  const long n = allocations_in([] {
    auto* v = new std::vector<double>(100);
    delete v;
  });
  CHECK(n >= 2);
}

TEST_CASE("newton iterations allocate nothing after set-up", "[hostile][alloc]") {
  const ir::Model ir_model = loaded_mesh();
  const runtime::Model model = runtime::lower(ir_model, ir::CaseId(0));
  runtime::SolverOptions options;
  options.tolerance = 1e-12;
  runtime::NewtonSolver solver(model, options);
  int steps = 0;
  const long n = allocations_in([&] {
    while (steps < 50 && solver.iterate()) ++steps;
  });
  INFO("iterations run: " << steps);
  CHECK(steps >= 2);
  CHECK(n == 0);
}

TEST_CASE("relax allocates the same for 10 and for 1000 iterations", "[hostile][alloc]") {
  const ir::Model ir_model = loaded_mesh();
  const runtime::Model model = runtime::lower(ir_model, ir::CaseId(0));
  const auto run = [&](int iterations) {
    runtime::Workspace ws;
    runtime::init_workspace(model, ws);
    runtime::SolverOptions options;
    options.solver = runtime::SolverKind::relax;
    options.threshold = 1e-12;  // never reached: the cap decides how many iterations run
    options.max_iterations = iterations;
    runtime::SolveReport report;
    const long n = allocations_in([&] { report = runtime::relax(model, ws, options); });
    CHECK(report.iterations >= iterations - 1);
    return n;
  };
  const long short_run = run(10);
  const long long_run = run(1000);
  INFO("allocations: 10 iterations " << short_run << ", 1000 iterations " << long_run);
  CHECK(long_run == short_run);
}
