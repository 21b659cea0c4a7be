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

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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
  auto* probe = new int(3);
  delete probe;
  CHECK(g_allocations.load() == before + 1);
}
