// The API's kept Solver on the extensor model (studies/extensor/finger.sinew, case I): each
// iteration changes EC's force and solves, warm-started, through the public API (libsinew.so).
// Baselines in the same process: the same change through Model::solve (lower + set-up + the
// whole ladder from the start geometry each time), and a fresh compile + solve per change
// (what `sinew batch` pays per run). Threads: one Solver per thread, one shared Model.
// BM_KeptSolver/mechanics:0 leaves the moment arms and joint torques out of each Result.
#include <benchmark/benchmark.h>

#include <memory>

#include "sinew/sinew.hpp"

namespace {

std::shared_ptr<const sinew::Model> finger() {
  static std::shared_ptr<const sinew::Model> model = [] {
    sinew::Compilation c = sinew::compile_file(SINEW_SOURCE_DIR "/studies/extensor/finger.sinew");
    if (!c) throw std::runtime_error(c.diagnostics.text());
    return c.model;
  }();
  return model;
}

/// EC's force for iteration k: 20..30 N, a different value every time.
double force_at(int64_t k) { return 20 + static_cast<double>(k % 1000) * 0.01; }

// Arg 1: the Result with its moment arms and joint torques (the default); 0 without them
// (SolveOptions::joint_mechanics = false), the solve and the rest of the Result only.
void BM_KeptSolver(benchmark::State& state) {
  sinew::SolveOptions options;
  options.case_name = "I";
  options.joint_mechanics = state.range(0) != 0;
  sinew::Solver solver(finger(), options);
  int64_t k = 0, failed = 0;
  for (auto _ : state) {
    solver.set_force("EC", force_at(k++));
    sinew::Result r = solver.solve();
    failed += r.converged ? 0 : 1;
    benchmark::DoNotOptimize(r.elements.data());
  }
  state.SetItemsProcessed(k);  // items/s: solves per second, all threads together
  state.counters["failed"] = static_cast<double>(failed);
  state.counters["cold"] = solver.cold_solves();
}
BENCHMARK(BM_KeptSolver)
    ->ArgName("mechanics")
    ->Arg(1)
    ->Arg(0)
    ->Threads(1)
    ->Threads(2)
    ->UseRealTime();

void BM_ModelSolve(benchmark::State& state) {
  sinew::SolveOptions options;
  options.case_name = "I";
  int64_t k = 0;
  for (auto _ : state) {
    sinew::Result r = finger()->solve(options);
    benchmark::DoNotOptimize(r.elements.data());
    ++k;
  }
  state.SetItemsProcessed(k);  // items/s: solves per second, all threads together
}
BENCHMARK(BM_ModelSolve)->Threads(1)->Threads(2)->UseRealTime();

void BM_CompileAndSolve(benchmark::State& state) {
  sinew::SolveOptions solve;
  solve.case_name = "I";
  int64_t k = 0;
  for (auto _ : state) {
    sinew::CompileOptions options;
    options.params["shift_F"] = std::to_string(static_cast<double>(k % 100) * 0.001) + "mm";
    sinew::Compilation c =
        sinew::compile_file(SINEW_SOURCE_DIR "/studies/extensor/finger.sinew", options);
    sinew::Result r = c.model->solve(solve);
    benchmark::DoNotOptimize(r.elements.data());
    ++k;
  }
  state.SetItemsProcessed(k);  // items/s: solves per second, all threads together
}
BENCHMARK(BM_CompileAndSolve)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
