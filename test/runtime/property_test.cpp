// A property over generated random networks (seeded): where relax converges to a tight
// threshold, newton converges too, to the same tensions. The networks are junctions of
// tension-only strands between free nodes and grounded anchors, some strands slack at the
// start, loaded at random: their energy is convex, so the tensions at equilibrium are unique
// and the two solvers must agree. Fewer networks under the sanitizers (same seeds).
#include <catch2/catch.hpp>
#include <random>

#include "test/common/sanitized.hpp"
#include "test/runtime/build.hpp"

namespace sinew::test {
namespace {

constexpr int kNetworks = sinew_test::kSanitized ? 150 : 2000;

/// Network `seed`: 2-6 free nodes in a 40 mm box, 6 anchors on a 100 mm sphere around it;
/// every free node tied to 3-4 anchors and to 1-2 other free nodes (junctions); rest lengths
/// 0.9-1.1 of the start length (slack strands among them); a load of up to 20 N on each.
ir::Model random_network(uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1), frac(0, 1);
  Builder b;
  std::vector<ir::NodeId> anchors, free;
  for (int i = 0; i < 6; ++i) {
    ir::Vec3 d{unit(rng), unit(rng), unit(rng)};
    const double n = std::max(norm(d), 1e-3);
    anchors.push_back(
        b.ground("G" + std::to_string(i), {100 * d[0] / n, 100 * d[1] / n, 100 * d[2] / n}));
  }
  const int count = 2 + static_cast<int>(rng() % 5);
  for (int i = 0; i < count; ++i)
    free.push_back(
        b.node("N" + std::to_string(i), {20 * unit(rng), 20 * unit(rng), 20 * unit(rng)}));
  int strands = 0;
  auto tie = [&](ir::NodeId a, ir::NodeId c) {
    const double l = dist(b.m.node(a).position, b.m.node(c).position);
    b.tendon("S" + std::to_string(strands++), {a, c}, 100 + 900 * frac(rng),
             l * (0.9 + 0.2 * frac(rng)));
  };
  for (int i = 0; i < count; ++i) {
    const int ties = 3 + static_cast<int>(rng() % 2);
    const size_t first = rng() % anchors.size();
    for (int k = 0; k < ties; ++k) tie(free[static_cast<size_t>(i)], anchors[(first + 2 * k) % 6]);
    if (i > 0) tie(free[static_cast<size_t>(i)], free[rng() % static_cast<size_t>(i)]);
    if (i > 1 && rng() % 2) tie(free[static_cast<size_t>(i)], free[0]);
    b.load(free[static_cast<size_t>(i)], {20 * unit(rng), 20 * unit(rng), 20 * unit(rng)});
  }
  return b.m;
}

}  // namespace

TEST_CASE(
    "random junction networks: where relax converges, newton converges to the same "
    "tensions",
    "[runtime][property]") {
  int compared = 0, relax_failed = 0;
  for (uint32_t seed = 1; seed <= kNetworks; ++seed) {
    CAPTURE(seed);
    const ir::Model m = random_network(seed);
    runtime::SolverOptions tight;
    tight.threshold = 1e-7;
    const auto relaxed = solve(m, runtime::SolverKind::relax, tight);
    if (!relaxed.report.converged()) {
      ++relax_failed;
      continue;
    }
    const auto newton = solve(m, runtime::SolverKind::newton);
    INFO(newton.report.detail);
    REQUIRE(newton.report.converged());
    for (size_t e = 0; e < m.elements.size(); ++e)
      REQUIRE(newton.elements[e].tension == Approx(relaxed.elements[e].tension).margin(1e-6));
    ++compared;
  }
  INFO("relax failed on " << relax_failed);
  CHECK(compared >= kNetworks * 9 / 10);
}

}  // namespace sinew::test
