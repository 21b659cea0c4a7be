// The "what a user would pick instead" baseline: the same equilibrium equations (net force on
// every free coordinate = 0) as a general-purpose nonlinear least-squares problem solved by
// Ceres 2.1 (Levenberg-Marquardt, sparse normal Cholesky, automatic derivatives). Only models
// that this plain formulation can express are used: free and grounded nodes, two-node
// elements with linear or tension-only linear laws, no wraps, no contacts. Units: mm, N.
#include <benchmark/benchmark.h>
#include <ceres/ceres.h>
#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <vector>

#include "bench/heap_meter.hpp"
#include "bench/models.hpp"

namespace sinew::bench {
namespace {

bool expressible(const ir::Model& m) {
  for (const ir::Node& n : m.nodes)
    if ((n.kind != ir::NodeKind::free && n.kind != ir::NodeKind::grounded) || !n.contacts.empty())
      return false;
  for (const ir::Element& e : m.elements) {
    const bool law_ok = e.law.kind == ir::LawKind::linear ||
                        e.law.kind == ir::LawKind::tension_linear ||
                        e.law.kind == ir::LawKind::length_actuator;
    if (e.path.size() != 2 || !e.wraps.empty() || !law_ok || e.rest_length <= 0) return false;
  }
  return m.cases.size() <= 1 && (m.cases.empty() || m.cases[0].muscles.empty());
}

/// One strand seen from one of its end nodes: the other end is a parameter block (free) or a
/// fixed position (grounded).
struct Strand {
  int other_block = -1;  ///< index among the cost function's parameter blocks, -1: fixed
  ir::Vec3 other_fixed{};
  double rest_length = 0;  ///< mm
  double ea = 0;           ///< N
  bool compresses = false;
};

/// Residual of one free node: the 3 components of the net force on it (N).
struct NodeBalance {
  std::vector<Strand> strands;
  ir::Vec3 load{};  ///< N

  template <class T>
  bool operator()(T const* const* blocks, T* residual) const {
    const T* x = blocks[0];
    for (int k = 0; k < 3; ++k) residual[k] = T(load[static_cast<size_t>(k)]);
    for (const Strand& s : strands) {
      T d[3];
      for (int k = 0; k < 3; ++k) {
        const T other = s.other_block >= 0 ? blocks[s.other_block][k]
                                           : T(s.other_fixed[static_cast<size_t>(k)]);
        d[k] = other - x[k];
      }
      const T l = ceres::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      T tension = T(s.ea) * (l - T(s.rest_length)) / T(s.rest_length);
      if (!s.compresses && tension < T(0)) tension = T(0);
      for (int k = 0; k < 3; ++k) residual[k] += tension * d[k] / l;
    }
    return true;
  }
};

struct Problem {
  std::vector<ir::Vec3> x;                   ///< per node, mm (the parameter blocks of free nodes)
  std::vector<const NodeBalance*> balances;  ///< per free node, owned by the ceres problem
};

/// Builds the problem at the model's start positions; returns the balances for the residual.
std::unique_ptr<ceres::Problem> build(const ir::Model& m, Problem& p) {
  p.x.clear();
  for (const ir::Node& n : m.nodes) p.x.push_back(n.position);
  std::vector<ir::Vec3> loads(m.nodes.size(), ir::Vec3{});
  if (!m.cases.empty())
    for (const ir::PointLoad& l : m.cases[0].loads)
      for (size_t k = 0; k < 3; ++k) loads[l.node.index()][k] += l.force[k];
  std::vector<std::vector<size_t>> incident(m.nodes.size());
  for (size_t e = 0; e < m.elements.size(); ++e)
    for (ir::NodeId n : m.elements[e].path) incident[n.index()].push_back(e);

  auto problem = std::make_unique<ceres::Problem>();
  p.balances.clear();
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    if (m.nodes[i].kind != ir::NodeKind::free) continue;
    auto* balance = new NodeBalance;
    balance->load = loads[i];
    std::vector<double*> blocks = {p.x[i].data()};
    for (size_t e : incident[i]) {
      const ir::Element& el = m.elements[e];
      const size_t other = el.path[0].index() == i ? el.path[1].index() : el.path[0].index();
      Strand s;
      s.rest_length = el.rest_length;
      s.ea = el.law.ea;
      s.compresses = el.law.kind == ir::LawKind::linear;
      if (m.nodes[other].kind == ir::NodeKind::free) {
        s.other_block = static_cast<int>(blocks.size());
        blocks.push_back(p.x[other].data());
      } else {
        s.other_fixed = m.nodes[other].position;
      }
      balance->strands.push_back(s);
    }
    auto* cost = new ceres::DynamicAutoDiffCostFunction<NodeBalance, 8>(balance);
    for (size_t b = 0; b < blocks.size(); ++b) cost->AddParameterBlock(3);
    cost->SetNumResiduals(3);
    problem->AddResidualBlock(cost, nullptr, blocks);
    p.balances.push_back(balance);
  }
  return problem;
}

/// The same stopping measure as sinew's solvers: the largest |force component| on a free node.
double max_residual(ceres::Problem& problem) {
  std::vector<double> residuals;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, &residuals, nullptr, nullptr);
  double worst = 0;
  for (double r : residuals) worst = std::max(worst, std::abs(r));
  return worst;
}

void solve(benchmark::State& state, std::shared_ptr<const ir::Model> model) {
  ceres::Solver::Summary summary;
  double residual = 0;
  size_t peak = 0;
  for (auto _ : state) {
    reset_heap_peak();
    const size_t before = heap_live_bytes();
    Problem p;
    auto problem = build(*model, p);
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    options.max_num_iterations = 500;
    options.function_tolerance = 1e-30;
    options.gradient_tolerance = 1e-30;
    options.parameter_tolerance = 1e-20;
    options.num_threads = 1;
    options.logging_type = ceres::SILENT;
    ceres::Solve(options, problem.get(), &summary);
    residual = max_residual(*problem);
    peak = std::max(peak, heap_peak_bytes() - before);
  }
  state.counters["nodes"] = static_cast<double>(model->nodes.size());
  state.counters["iterations"] = static_cast<double>(summary.iterations.size());
  state.counters["residual_N"] = residual;
  state.counters["converged"] = residual <= 1e-9 ? 1 : 0;
  state.counters["peak_heap_B"] = static_cast<double>(peak);
}

void register_all() {
  const auto add = [](const std::string& name, ir::Model m) {
    if (!expressible(m)) return;
    auto model = std::make_shared<const ir::Model>(std::move(m));
    benchmark::RegisterBenchmark(fmt::format("solve/ceres/{}", name).c_str(), solve, model)
        ->Unit(benchmark::kMicrosecond)
        ->MinTime(0.2);
  };
  for (Example& example : compiled_examples())
    add("example/" + example.name, std::move(example.model));
  for (Family family : {Family::chain, Family::mesh, Family::tree})
    for (size_t nodes : {100u, 1'000u, 10'000u, 100'000u})
      add(fmt::format("{}/{}", to_string(family), nodes), generated(family, nodes));
}

}  // namespace
}  // namespace sinew::bench

int main(int argc, char** argv) {
  google::InitGoogleLogging(argv[0]);
  benchmark::Initialize(&argc, argv);
  sinew::bench::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
