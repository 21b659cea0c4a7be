// The topology study's sweep (issue 12): 40 seeded samples of studies/extensor/finger.sinew
// with shift_F, shift_G, shift_B, shift_I uniform in +-2 mm, both topologies, every case.
// One benchmark iteration solves them all with one solver; counters: the fraction solved
// (checked converged), the median and mean time of one solve (us), and how many were solved
// by a strategy other than newton's direct solve. bench/report prints them side by side.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <random>
#include <vector>

#include "frontend/compile.hpp"
#include "ir/verify.hpp"
#include "runtime/solve.hpp"

namespace sinew::bench {
namespace {

struct Sample {
  ir::Model model;
};

std::vector<Sample> samples() {
  const std::string path = std::string(SINEW_SOURCE_DIR) + "/studies/extensor/finger.sinew";
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> shift(-2, 2);
  std::vector<Sample> out;
  for (int s = 0; s < 40; ++s) {
    frontend::CompileOptions options;
    for (const char* p : {"shift_F", "shift_G", "shift_B", "shift_I"})
      options.sets.push_back({p, fmt::format("{:.6f}mm", shift(rng)), {}});
    for (const char* topology : {"winslow", "garcia_elias"}) {
      frontend::CompileOptions o = options;
      o.variants.push_back({"topology", topology, {}});
      support::SourceManager sm;
      support::DiagnosticEngine diags(sm);
      auto model = frontend::compile_file(path, sm, diags, o);
      if (model && ir::verify(*model, diags)) out.push_back({std::move(*model)});
    }
  }
  return out;
}

void sweep(benchmark::State& state, std::shared_ptr<const std::vector<Sample>> all,
           runtime::SolverOptions options) {
  std::vector<double> times;
  int solved = 0, total = 0, rescued = 0;
  for (auto _ : state) {
    times.clear();
    solved = total = rescued = 0;
    for (const Sample& s : *all)
      for (size_t c = 0; c < std::max<size_t>(s.model.cases.size(), 1); ++c) {
        const auto which = s.model.cases.empty()
                               ? std::nullopt
                               : std::optional<ir::CaseId>(ir::CaseId(static_cast<int32_t>(c)));
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = runtime::solve_case(s.model, which, options);
        times.push_back(
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                .count());
        ++total;
        solved += r.report.converged() ? 1 : 0;
        rescued += r.report.converged() && r.report.attempts.size() > 1 ? 1 : 0;
      }
  }
  std::sort(times.begin(), times.end());
  double sum = 0;
  for (double t : times) sum += t;
  state.counters["solves"] = total;
  state.counters["solved_fraction"] = total ? double(solved) / total : 0;
  state.counters["rescued"] = rescued;
  state.counters["median_us"] = times.empty() ? 0 : times[times.size() / 2];
  state.counters["mean_us"] = times.empty() ? 0 : sum / double(times.size());
}

void register_all() {
  auto all = std::make_shared<const std::vector<Sample>>(samples());
  runtime::SolverOptions relax;
  relax.solver = runtime::SolverKind::relax;
  runtime::SolverOptions newton;
  benchmark::RegisterBenchmark("sweep/relax_0.25/extensor_40x2", sweep, all, relax)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1);
  benchmark::RegisterBenchmark("sweep/newton_1e-9/extensor_40x2", sweep, all, newton)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(3);
}

}  // namespace
}  // namespace sinew::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  sinew::bench::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
