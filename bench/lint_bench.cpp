// The lint passes on large models (issue 14: "every lint is at most n log n"): a star of n
// strands on one node (W1014 was cubic there) and a chain of n nodes, n = 10^3..10^5. Growth
// is read from the times by bench/report (ratios in one run), never asserted.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "lint/lint.hpp"
#include "ir/model.hpp"
#include "support/diagnostics.hpp"

namespace sinew::bench {
namespace {

ir::NodeId add_node(ir::Model& m, ir::Vec3 at, ir::NodeKind kind) {
  ir::Node n;
  n.name = fmt::format("N{}", m.nodes.size());
  n.position = at;
  n.kind = kind;
  m.nodes.push_back(std::move(n));
  return ir::NodeId(static_cast<int32_t>(m.nodes.size() - 1));
}

void add_strand(ir::Model& m, ir::NodeId a, ir::NodeId b, double ea) {
  ir::Element e;
  e.name = fmt::format("S{}", m.elements.size());
  e.kind = ir::ElementKind::tendon;
  e.path = {a, b};
  const auto& p = m.node(a).position;
  const auto& q = m.node(b).position;
  e.rest_length = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]) * 0.99;
  e.law.kind = ir::LawKind::tension_linear;
  e.law.ea = ea;
  e.radius = 0.5;
  m.elements.push_back(std::move(e));
}

/// A free hub tied to n grounded points on a 100 mm circle (EA alternating 785 / 1570 N).
ir::Model star(size_t n) {
  ir::Model m;
  const auto hub = add_node(m, {0, 0, 0}, ir::NodeKind::free);
  for (size_t i = 0; i < n; ++i) {
    const double a = 2 * 3.141592653589793 * static_cast<double>(i) / static_cast<double>(n);
    add_strand(m, hub,
               add_node(m, {100 * std::cos(a), 100 * std::sin(a), 0}, ir::NodeKind::grounded),
               i % 2 ? 785 : 1570);
  }
  return m;
}

/// A cable of n nodes along x, both ends grounded.
ir::Model chain(size_t n) {
  ir::Model m;
  ir::NodeId last = add_node(m, {0, 0, 0}, ir::NodeKind::grounded);
  for (size_t i = 1; i < n; ++i) {
    const auto next = add_node(m, {10.0 * static_cast<double>(i), 0, 0},
                               i + 1 == n ? ir::NodeKind::grounded : ir::NodeKind::free);
    add_strand(m, last, next, 785);
    last = next;
  }
  return m;
}

void lint_model(benchmark::State& state, std::shared_ptr<const ir::Model> model) {
  size_t reported = 0;
  for (auto _ : state) {
    support::SourceManager sm;
    support::DiagnosticEngine diags(sm);
    lint::run(*model, diags);
    reported = diags.diagnostics().size();
  }
  state.counters["elements"] = static_cast<double>(model->elements.size());
  state.counters["findings"] = static_cast<double>(reported);
}

void register_all() {
  for (size_t n : {1'000u, 10'000u, 100'000u}) {
    for (const auto& [family, model] :
         {std::pair{"star", std::make_shared<const ir::Model>(star(n))},
          std::pair{"chain", std::make_shared<const ir::Model>(chain(n))}})
      benchmark::RegisterBenchmark(fmt::format("lint/{}/{}", family, n).c_str(), lint_model, model)
          ->Unit(benchmark::kMillisecond);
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
