// Every sensitivity of the extensor model (studies/extensor/finger.sinew, case I) against a
// plain solve in the same process (issue 18 item 4: target < 3 solves' time). BM_Solve:
// solve_case from the compiled IR. BM_SensitivitiesInputs: from the solved result, every
// output against every muscle force, modulus and load component (one dense factorisation).
// BM_SensitivitiesAll: the same plus every param, each compiled again at value +/- step.
#include <benchmark/benchmark.h>

#include "engine/pipeline.hpp"
#include "engine/sensitivity_params.hpp"
#include "engine/session.hpp"
#include "runtime/packed.hpp"
#include "runtime/sensitivity.hpp"

namespace {

const char* const kPath = SINEW_SOURCE_DIR "/studies/extensor/finger.sinew";

struct Finger {
  sinew::ir::Model model;
  std::optional<sinew::ir::CaseId> which;
  sinew::runtime::CaseResult result;
};

const Finger& finger() {
  static const Finger f = [] {
    sinew::engine::Session session;
    auto m = sinew::engine::compile_and_verify(kPath, {}, session);
    if (!m) throw std::runtime_error("the extensor model does not compile");
    Finger out{*m, sinew::ir::CaseId(0), {}};
    out.result = sinew::runtime::solve_case(out.model, out.which);
    return out;
  }();
  return f;
}

void BM_Solve(benchmark::State& state) {
  const Finger& f = finger();
  for (auto _ : state) {
    auto r = sinew::runtime::solve_case(f.model, f.which);
    benchmark::DoNotOptimize(r.elements.data());
  }
}
BENCHMARK(BM_Solve)->Unit(benchmark::kMillisecond);

void BM_SensitivitiesInputs(benchmark::State& state) {
  const Finger& f = finger();
  size_t rows = 0;
  for (auto _ : state) {
    const auto packed = sinew::runtime::lower(f.model, f.which);
    const auto s = sinew::runtime::sensitivities(f.model, packed, f.result,
                                                 sinew::runtime::input_parameters(f.model, packed));
    rows = s.rows.size();
    benchmark::DoNotOptimize(s.rows.data());
  }
  state.counters["rows"] = static_cast<double>(rows);
}
BENCHMARK(BM_SensitivitiesInputs)->Unit(benchmark::kMillisecond);

void BM_SensitivitiesAll(benchmark::State& state) {
  const Finger& f = finger();
  size_t rows = 0;
  for (auto _ : state) {
    sinew::engine::Session session;
    const auto s = sinew::engine::case_sensitivities(
        f.model, f.which, f.result, sinew::engine::file_recompiler(kPath, {}, session));
    rows = s.rows.size();
    benchmark::DoNotOptimize(s.rows.data());
  }
  state.counters["rows"] = static_cast<double>(rows);
}
BENCHMARK(BM_SensitivitiesAll)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
