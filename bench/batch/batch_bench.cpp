// Batch throughput in runs per second: each iteration runs a batch of kRuns runs of one model
// (compile + verify + solve every case, rows rendered) through the batch's ordered thread
// pool with 1 or 2 threads. Models: studies/extensor/*.sinew if present, else
// examples/legacy/*.sinew. Run: build-x/bench/batch/bench_batch (from any directory).
// `extensor_params/cached:0|1|2`: the issue-19 measure, case solves per second on one core of
// a plan that moves the extensor's nodes (a param per run, every case), in one process:
// 0 every run reads and parses the file and sets newton up for each case; 1 the run cache
// keeps the parse only (the CLI's path until newton's set-up was kept); 2 it keeps the parse
// and newton's set-up per shape (the CLI's path).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>

#include "batch/batch_pool.hpp"
#include "batch/batch_run.hpp"
#include "batch/batch_table.hpp"

namespace fs = std::filesystem;
using namespace sinew::cli::batch;

namespace {

constexpr size_t kRuns = 16;

std::vector<fs::path> models() {
  for (const char* dir : {"studies/extensor", "examples/legacy"}) {
    fs::path d = fs::path(SINEW_SOURCE_DIR) / dir;
    std::vector<fs::path> found;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(d, ec))
      if (e.path().extension() == ".sinew") found.push_back(e.path());
    std::sort(found.begin(), found.end());
    if (!found.empty()) return found;
  }
  return {};
}

void run_batch(benchmark::State& state, const fs::path& model) {
  Plan plan;
  plan.files.assign(kRuns, FilePlan{model.string(), {}, {}});
  auto jobs = static_cast<unsigned>(state.range(0));
  size_t failed = 0, bytes = 0;
  for (auto _ : state) {
    std::function<RunOutcome(size_t)> work = [&](size_t i) {
      return execute_run(plan, run_key(plan, i));
    };
    std::function<void(size_t, RunOutcome &&)> sink = [&](size_t i, RunOutcome&& o) {
      failed += o.failed;
      bytes += render_run(plan, run_key(plan, i), o.rows, Format::csv).size();
    };
    std::function<void(size_t)> tick = [](size_t) {};
    run_ordered<RunOutcome>(kRuns, jobs, work, sink, tick, nullptr);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kRuns));
  state.counters["failed_runs"] = static_cast<double>(failed);
  state.counters["csv_bytes_per_run"] =
      static_cast<double>(bytes) / static_cast<double>(state.iterations() * kRuns);
}

// 64 runs of finger.sinew, t_B (where B sits on the proximal phalanx) changed every run.
void extensor_params(benchmark::State& state) {
  Plan plan;
  plan.files.push_back(FilePlan{SINEW_SOURCE_DIR "/studies/extensor/finger.sinew", {}, {}});
  ParamAxis axis{"t_B", "", {}, Dist::none, 0, 0};
  for (int i = 0; i < 64; ++i) axis.values.push_back(0.30 + 0.001 * i);
  plan.params.push_back(axis);
  const int64_t level = state.range(0);
  const bool cached = level != 0;
  size_t failed = 0, solves = 0;
  for (auto _ : state) {
    RunCache cache(level == 2);  // a new batch each iteration: its first run parses
    for (size_t run = 0; run < plan.total(); ++run) {
      RunOutcome o = execute_run(plan, run_key(plan, run), cached ? &cache : nullptr);
      failed += o.failed;
      std::string last;
      for (const Row& r : o.rows)
        if (r.case_name != last) ++solves, last = r.case_name;
      benchmark::DoNotOptimize(render_run(plan, run_key(plan, run), o.rows, Format::csv));
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(solves));  // case solves per second
  state.counters["failed_runs"] = static_cast<double>(failed);
  state.counters["solves_per_run"] =
      static_cast<double>(solves) / static_cast<double>(state.iterations() * plan.total());
}

}  // namespace

int main(int argc, char** argv) {
  for (const auto& m : models())
    benchmark::RegisterBenchmark(("batch/" + m.filename().string()).c_str(), run_batch, m)
        ->ArgName("jobs")
        ->Arg(1)
        ->Arg(2)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  if (std::filesystem::exists(SINEW_SOURCE_DIR "/studies/extensor/finger.sinew"))
    benchmark::RegisterBenchmark("batch/extensor_params", extensor_params)
        ->ArgName("cached")
        ->Arg(0)
        ->Arg(1)
        ->Arg(2)
        ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
