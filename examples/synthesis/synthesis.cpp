// Computational synthesis through the C++ API (docs/api.md): which bands of a small
// extensor-like network, and where its radial insertion sits, best reproduce a target table
// of the forces arriving at the three insertions?
//
// The muscle M pulls the junction J with 30 N. Candidate bands: J-C (central slip), J-R, J-U,
// J-K, K-R, K-C, with K a lateral junction. A topology is any subset in which every free node
// holds two strands or more; each is built once (sinew::Builder), set up once (sinew::Solver)
// and solved for 9 placements of R (a continuous parameter, y = 8..16 mm) with set_position.
// Units: mm, N.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sinew/sinew.hpp>
#include <string>
#include <tuple>
#include <vector>

namespace {

struct Band {
  const char* name;
  const char* a;
  const char* b;
};
constexpr Band kBands[] = {{"JC", "J", "C"}, {"JR", "J", "R"}, {"JU", "J", "U"},
                           {"JK", "J", "K"}, {"KR", "K", "R"}, {"KC", "K", "C"}};
constexpr int kBandCount = 6;

/// The force (N) the target table asks at each insertion: measured on a network the search
/// does not know (JC+JU+JK+KR with R at y = 10 mm), rounded to 0.01 N. The search should
/// find it again, and show what comes close.
constexpr double kTarget[3] = {15.24, 6.04, 9.25};  // C, R, U
const char* const kInsertions[3] = {"C", "R", "U"};

bool has(unsigned mask, int band) { return (mask >> band) & 1u; }

/// Every free node holds at least two strands (J also holds the muscle).
bool plausible(unsigned mask) {
  int at_j = 0, at_k = 0;
  for (int i = 0; i < kBandCount; ++i) {
    if (!has(mask, i)) continue;
    at_j += kBands[i].a[0] == 'J';
    at_k += kBands[i].a[0] == 'K' || kBands[i].b[0] == 'K';
  }
  return at_j >= 2 && (at_k == 0 || at_k >= 2);
}

sinew::Builder network(unsigned mask) {
  sinew::Builder b;
  b.node("O", {-50, 0, 0}, "grounded")
      .node("J", {0, 0, 0})
      .node("C", {40, 0, 0}, "grounded")
      .node("R", {40, 12, 0}, "grounded")
      .node("U", {40, -12, 0}, "grounded");
  if (has(mask, 3) || has(mask, 4) || has(mask, 5)) b.node("K", {18, 7, 0});
  for (int i = 0; i < kBandCount; ++i)
    if (has(mask, i)) b.strand(kBands[i].name, {kBands[i].a, kBands[i].b}, 0, 1000, 0.5);
  b.muscle("M", "J", "O", 30);
  return b;
}

/// Relative RMS error of the insertion forces (the reactions' magnitudes) against kTarget.
double score(const sinew::Result& r) {
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    const auto& reaction = r.node(kInsertions[k]).reaction;
    const double f = reaction ? std::hypot((*reaction)[0], (*reaction)[1], (*reaction)[2]) : 0;
    sum += std::pow((f - kTarget[k]) / kTarget[k], 2);
  }
  return std::sqrt(sum / 3);
}

struct Candidate {
  std::string bands;
  double y_r = 0;  ///< mm, R's placement
  double error = 0;
};

}  // namespace

int main() {
  std::vector<Candidate> ranked;
  int topologies = 0, solves = 0, unsolved = 0;
  for (unsigned mask = 1; mask < (1u << kBandCount); ++mask) {
    if (!plausible(mask)) continue;
    sinew::Compilation c = network(mask).build();
    if (!c) {
      std::fprintf(stderr, "%s", c.diagnostics.text().c_str());
      return 1;
    }
    ++topologies;
    sinew::Solver solver(c.model);
    std::string bands;
    for (int i = 0; i < kBandCount; ++i)
      if (has(mask, i)) bands += std::string(bands.empty() ? "" : "+") + kBands[i].name;
    for (int step = 0; step <= 8; ++step) {
      const double y = 8 + step;
      solver.set_position("R", {40, y, 0});
      sinew::Result r = solver.solve();
      ++solves;
      if (!r.converged) {  // told, never ranked
        ++unsolved;
        continue;
      }
      ranked.push_back({bands, y, score(r)});
    }
  }
  // Fits equal to 1e-9 (the solver's rounding, not the network) tie, and the simpler network
  // ranks first: a band that stays slack (KC beside JC+JU+JK+KR) changes no force.
  const auto key = [](const Candidate& c) {
    return std::make_tuple(std::llround(c.error * 1e9),
                           std::count(c.bands.begin(), c.bands.end(), '+'), c.bands);
  };
  std::sort(ranked.begin(), ranked.end(),
            [&](const Candidate& a, const Candidate& b) { return key(a) < key(b); });
  std::printf("%d topologies, %d solves, %d not solved\n", topologies, solves, unsolved);
  std::printf("target at C, R, U: %.2f, %.2f, %.2f N\n", kTarget[0], kTarget[1], kTarget[2]);
  std::printf("rank  bands              R.y (mm)  rms error\n");
  for (size_t i = 0; i < std::min<size_t>(5, ranked.size()); ++i)
    std::printf("%4zu  %-18s %8.1f  %8.3f %%\n", i + 1, ranked[i].bands.c_str(), ranked[i].y_r,
                100 * ranked[i].error);
  return unsolved == 0 ? 0 : 3;
}
