// Parse and compile throughput: a generated legacy netlist of about 50 MB, and a full-language
// model that generates 10^4..10^6 tendons through loops (compile only: its source is 11 lines).
// Counters: statements (source lines for the netlist, generated statements for the loop model) and
// statements per second; bytes per second for the parse. One iteration each: a single run takes
// seconds.
#include <benchmark/benchmark.h>

#include <string>

#include "bench/heap_meter.hpp"
#include "bench/models.hpp"
#include "frontend/compile.hpp"
#include "grammar/syntax.hpp"
#include "support/diagnostics.hpp"
#include "support/source.hpp"

namespace sinew::bench {
namespace {

constexpr size_t kNetlistBytes = 50u << 20;  // 50 MiB
constexpr size_t kLoopElements = 1'000'000;

struct Source {
  std::string text;
  size_t statements = 0;
};

const Source& netlist() {
  static const Source source = [] {
    Source s;
    s.text = legacy_netlist(kNetlistBytes, s.statements);
    return s;
  }();
  return source;
}

void report(benchmark::State& state, size_t statements, size_t bytes, size_t peak, bool ok) {
  state.counters["statements"] = static_cast<double>(statements);
  state.counters["statements_per_s"] =
      benchmark::Counter(static_cast<double>(statements) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.counters["peak_heap_B"] = static_cast<double>(peak);
  state.counters["ok"] = ok ? 1 : 0;
  state.SetBytesProcessed(static_cast<int64_t>(bytes) * state.iterations());
}

template <class Run>
void measure(benchmark::State& state, const std::string& text, size_t statements, Run run) {
  bool ok = false;
  size_t peak = 0;
  for (auto _ : state) {
    reset_heap_peak();
    const size_t before = heap_live_bytes();
    support::SourceManager sm;
    const support::FileId file = sm.add("bench.sinew", text);
    support::DiagnosticEngine diags(sm);
    ok = run(file, sm, diags);
    peak = std::max(peak, heap_peak_bytes() - before);
  }
  if (!ok) state.SkipWithError("the source did not compile cleanly");
  report(state, statements, text.size(), peak, ok);
}

bool parse_only(support::FileId file, support::SourceManager& sm, support::DiagnosticEngine& d) {
  syntax::File tree;
  return grammar::parse(file, sm, d, tree);
}

bool full_compile(support::FileId file, support::SourceManager& sm, support::DiagnosticEngine& d) {
  // 10^6 generated tendons with their joints need ~0.9 GB: past the default memory limit of
  // elaboration (512 MiB), which a model this large raises.
  frontend::CompileOptions opt;
  opt.memory_limit = size_t{2} << 30;
  return frontend::compile(file, sm, d, opt).has_value();
}

void BM_ParseLegacy(benchmark::State& state) {
  measure(state, netlist().text, netlist().statements, parse_only);
}
void BM_CompileLegacy(benchmark::State& state) {
  measure(state, netlist().text, netlist().statements, full_compile);
}
void BM_CompileLoops(benchmark::State& state) {
  const auto n = static_cast<size_t>(state.range(0));
  measure(state, loop_model(n), 2 * n + 2, full_compile);
}

BENCHMARK(BM_ParseLegacy)
    ->Name("compile/parse/legacy_50MB")
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CompileLegacy)
    ->Name("compile/full/legacy_50MB")
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CompileLoops)
    ->Name("compile/full/loops")
    ->Arg(10'000)
    ->Arg(100'000)
    ->Arg(kLoopElements)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sinew::bench

BENCHMARK_MAIN();
