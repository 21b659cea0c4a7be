// newton against relax (the paper's algorithm) on the examples and on generated chains,
// meshes and trees of 10^2..10^5 nodes. Counters: nodes, iterations, final residual (N),
// converged (1/0) and peak heap (bytes) of one solve. Ratios are computed by bench/report
// from one run of this binary, never asserted here.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <memory>
#include <utility>
#include <vector>

#include "bench/heap_meter.hpp"
#include "bench/models.hpp"
#include "runtime/solve.hpp"

namespace sinew::bench {
namespace {

// Relax moves every node by force / stiffness once per iteration, so its iteration count grows
// with the network's diameter; beyond this size one solve takes minutes and is skipped.
constexpr size_t kRelaxMaxNodes = 1'000;

std::optional<ir::CaseId> first_case(const ir::Model& m) {
  if (m.cases.empty()) return std::nullopt;
  return ir::CaseId(0);
}

void solve(benchmark::State& state, std::shared_ptr<const ir::Model> model,
           runtime::SolverOptions options) {
  runtime::CaseResult result;
  size_t peak = 0;
  for (auto _ : state) {
    reset_heap_peak();
    const size_t before = heap_live_bytes();
    result = runtime::solve_case(*model, first_case(*model), options);
    peak = std::max(peak, heap_peak_bytes() - before);
  }
  state.counters["nodes"] = static_cast<double>(model->nodes.size());
  state.counters["iterations"] = result.report.iterations;
  state.counters["residual_N"] = result.report.residual;
  state.counters["converged"] = result.report.converged() ? 1 : 0;
  state.counters["peak_heap_B"] = static_cast<double>(peak);
}

runtime::SolverOptions relax_to(double threshold) {
  runtime::SolverOptions o;
  o.solver = runtime::SolverKind::relax;
  o.threshold = threshold;
  return o;
}

runtime::SolverOptions newton_to(double tolerance) {
  runtime::SolverOptions o;
  o.solver = runtime::SolverKind::newton;
  o.tolerance = tolerance;
  return o;
}

/// Three runs per model: relax to 0.25 N (the paper's threshold), newton to the same 0.25 N,
/// and newton to 1e-9 N (what newton reaches in the time relax needs for 0.25 N).
void register_model(const std::string& name, std::shared_ptr<const ir::Model> model,
                    bool with_relax) {
  const auto add = [&](const std::string& run, runtime::SolverOptions options) {
    benchmark::RegisterBenchmark(fmt::format("solve/{}/{}", run, name).c_str(), solve, model,
                                 options)
        ->Unit(benchmark::kMicrosecond)
        ->MinTime(0.2);
  };
  if (with_relax) add("relax_0.25", relax_to(0.25));
  add("newton_0.25", newton_to(0.25));
  add("newton_1e-9", newton_to(1e-9));
}

/// Meshes: newton to 0.25 N with each factorisation forced, for the crossover of the automatic
/// choice (runs named newton_0.25_simplicial / newton_0.25_supernodal).
void register_factorizations(const std::string& name, std::shared_ptr<const ir::Model> model) {
  for (const auto& [label, kind] : {std::pair{"simplicial", runtime::Factorization::simplicial},
                                    std::pair{"supernodal", runtime::Factorization::supernodal}}) {
    runtime::SolverOptions o = newton_to(0.25);
    o.factorization = kind;
    benchmark::RegisterBenchmark(fmt::format("solve/newton_0.25_{}/{}", label, name).c_str(), solve,
                                 model, o)
        ->Unit(benchmark::kMicrosecond)
        ->MinTime(0.2);
  }
}

void register_all() {
  for (Example& example : compiled_examples()) {
    auto model = std::make_shared<const ir::Model>(std::move(example.model));
    register_model("example/" + example.name, model, true);
  }
  for (Family family : {Family::chain, Family::mesh, Family::tree}) {
    for (size_t nodes : {100u, 1'000u, 10'000u, 100'000u}) {
      auto model = std::make_shared<const ir::Model>(generated(family, nodes));
      const std::string name = fmt::format("{}/{}", to_string(family), nodes);
      register_model(name, model, nodes <= kRelaxMaxNodes);
      if (family == Family::mesh) register_factorizations(name, model);
    }
  }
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
