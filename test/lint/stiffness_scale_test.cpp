// W1014 computes each element's neighbour median from sorted per-node and per-pair lists
// (O(n log^2 n), lint/stiffness_outlier.cpp). This checks it against the plain definition
// (every element sharing a node, once, same class, median of log10 EA) on seeded random
// models with parallel strands, via paths and mixed classes, and on a 2000-strand star.
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <set>

#include "lint/context.hpp"
#include "test/lint/model_builder.hpp"

namespace sinew::lint::test {
namespace {

using support::Code;

/// The names W1014 should flag, by its definition, computed the slow way.
std::set<std::string> expected_outliers(const ir::Model& m) {
  auto stiff = [](const ir::Element& e) {
    return e.law.kind != ir::LawKind::force_source && axial_stiffness(e) > 0;
  };
  std::set<std::string> out;
  for (size_t i = 0; i < m.elements.size(); ++i) {
    const ir::Element& e = m.elements[i];
    if (!stiff(e)) continue;
    std::set<size_t> seen;
    std::vector<double> logs;
    for (ir::NodeId n : e.path)
      for (size_t j = 0; j < m.elements.size(); ++j) {
        const ir::Element& o = m.elements[j];
        if (j == i || seen.count(j) || std::find(o.path.begin(), o.path.end(), n) == o.path.end())
          continue;
        seen.insert(j);
        if (stiff(o) && (o.kind == ir::ElementKind::bone) == (e.kind == ir::ElementKind::bone))
          logs.push_back(std::log10(axial_stiffness(o)));
      }
    if (logs.size() < 2) continue;
    std::sort(logs.begin(), logs.end());
    const size_t k = logs.size() / 2;
    const double median = logs.size() % 2 ? logs[k] : 0.5 * (logs[k - 1] + logs[k]);
    if (std::abs(std::log10(axial_stiffness(e)) - median) >= 2.0) out.insert(e.name);
  }
  return out;
}

std::set<std::string> flagged(ModelBuilder& b) {
  std::set<std::string> out;
  for (const auto& d : b.lint().diags)
    if (d.code == Code::lint_stiffness_outlier)
      for (const auto& e : b.m.elements)
        if (d.message.find("`" + e.name + "`") != std::string::npos) out.insert(e.name);
  return out;
}

}  // namespace

TEST_CASE("W1014 on random models: the fast median agrees with the definition") {
  int with_findings = 0;
  for (uint32_t seed = 1; seed <= 300; ++seed) {
    CAPTURE(seed);
    std::mt19937 rng(seed);
    ModelBuilder b;
    const int nodes = 4 + static_cast<int>(rng() % 8);
    std::vector<ir::NodeId> ids;
    for (int i = 0; i < nodes; ++i)
      ids.push_back(b.node("N" + std::to_string(i),
                           {double(rng() % 100), double(rng() % 100), double(rng() % 100)}));
    const int elements = 6 + static_cast<int>(rng() % 30);
    for (int k = 0; k < elements; ++k) {
      std::vector<ir::NodeId> path;
      const int len = rng() % 4 == 0 ? 3 : 2;
      while (static_cast<int>(path.size()) < len) {
        const auto n = ids[rng() % ids.size()];
        if (std::find(path.begin(), path.end(), n) == path.end()) path.push_back(n);
      }
      const bool bone = rng() % 5 == 0;
      const double modulus = std::pow(10.0, double(rng() % 7));  // 1 .. 1e6 MPa
      b.element("E" + std::to_string(k), bone ? ir::ElementKind::bone : ir::ElementKind::tendon,
                path, 10, modulus);
    }
    const auto want = expected_outliers(b.m);
    with_findings += want.empty() ? 0 : 1;
    CHECK(flagged(b) == want);
  }
  CHECK(with_findings > 50);  // the property was exercised
}

TEST_CASE("W1014 on a star of 2000 strands: the one slip is found, the rest are not") {
  ModelBuilder b;
  const auto hub = b.node("Hub", {0, 0, 0});
  for (int i = 0; i < 2000; ++i) {
    const double a = 2 * std::numbers::pi * i / 2000;
    b.tendon("S" + std::to_string(i),
             {hub, b.ground("G" + std::to_string(i), {100 * std::cos(a), 100 * std::sin(a), 0})});
  }
  b.m.elements[777].law.ea *= 1e6;
  CHECK(flagged(b) == std::set<std::string>{"S777"});
}

}  // namespace sinew::lint::test
