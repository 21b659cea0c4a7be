// The paper's findings (its text and table, EXTENSOR.md §1), each a predicate of
// studies/extensor/findings.json checked first on the published numbers (so the expectation
// comes from the paper, not from sinew) and then on sinew's tensions at the geometry calibrated
// on Case I (studies/extensor/calibrated.json), against the file's `measured` status: a change
// either way fails here, so findings.json and docs/extensor.md's table ("The paper's
// findings") stay true. Units: N.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>

#include "test/extensor/study.hpp"

using namespace sinew;
using namespace sinew::extensor_test;

TEST_CASE("calibrated.json was fitted to Case I only, inside its bounds") {
  std::ifstream in(SINEW_SOURCE_DIR "/studies/extensor/calibrated.json");
  nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j.at("fitted_cases") == nlohmann::json::array({"I"}));
  for (const auto& [name, b] : j.at("bounds").items()) {
    INFO(name);
    double v = j.at("calibrated").at(name).get<double>();
    CHECK(v >= b.at(0).get<double>());
    CHECK(v <= b.at(1).get<double>());
  }
}

TEST_CASE("the paper's findings: what holds and what does not at the calibrated geometry") {
  auto ref = paper();
  const auto sets = calibrated_sets();
  ModelRun m1 = solve(kModel1, runtime::SolverKind::newton, 0.25, sets);
  ModelRun m2 = solve(kModel2, runtime::SolverKind::newton, 0.25, sets);
  REQUIRE(m1.all_converged());
  REQUIRE(m2.all_converged());
  cli::compare::Table table = cli::compare::compare_runs(ref, m1, m2);
  INFO(cli::compare::render_table(table));
  const auto fs = paper_findings();
  REQUIRE(fs.size() == 15);
  for (const auto& f : fs) {
    INFO(f.id << ": " << f.text);
    REQUIRE(f.measured);
    using cli::compare::Values;
    CHECK(cli::compare::evaluate(f, table, Values::published).holds == true);  // the paper's
    CHECK(cli::compare::evaluate(f, table, Values::simulated).holds == *f.measured);
  }
  // The goal of the calibration: MAE <= 3 N in Case I (the fitted case) for both models.
  for (const auto& c : table.cases) {
    INFO("case " << c.case_name << ": MAE " << *c.mae1 << " / " << *c.mae2 << " N");
    if (c.case_name == "I") CHECK((*c.mae1 <= 3 && *c.mae2 <= 3));
    if (c.case_name == "III") CHECK((*c.mae1 <= 3 && *c.mae2 <= 3));
    if (c.case_name == "II") CHECK((*c.mae1 > 3 && *c.mae2 <= 3));  // Model 1 fails: docs
  }
}

TEST_CASE("robustness: each finding over 40 samples of the uncertain placements (+-2 mm)") {
  // F, G, B, I and the interosseous origin IO shifted uniformly in +-2 mm along their bones
  // (seeded), from the calibrated geometry, the same offsets in both models. The status at the
  // calibrated geometry must be that of at least half the samples; the counts are the "of 40
  // samples" column of docs/extensor.md (printed as warnings by `extensor_tests "robustness*"`).
  auto ref = paper();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> offset_mm(-2.0, 2.0);
  const auto fs = paper_findings();
  std::vector<int> held(fs.size(), 0);
  const int samples = 40;
  int solved = 0;
  for (int s = 0; s < samples; ++s) {
    auto sets = calibrated_sets();
    for (const char* p : {"shift_F", "shift_G", "shift_B", "shift_I", "shift_IO"})
      sets.push_back(fmt::format("{}={:.6f}mm", p, offset_mm(rng)));
    ModelRun m1 = solve(kModel1, runtime::SolverKind::newton, 0.25, sets);
    ModelRun m2 = solve(kModel2, runtime::SolverKind::newton, 0.25, sets);
    if (!m1.all_converged() || !m2.all_converged()) {
      std::string text;
      for (const auto& x : sets) text += " --set " + x;
      WARN("sample " << s << " did not converge (model 1: " << m1.all_converged()
                     << ", model 2: " << m2.all_converged() << "):" << text);
      continue;
    }
    ++solved;
    const cli::compare::Table table = cli::compare::compare_runs(ref, m1, m2);
    for (size_t k = 0; k < fs.size(); ++k)
      held[k] +=
          cli::compare::evaluate(fs[k], table, cli::compare::Values::simulated).holds == true;
  }
  CHECK(solved == samples);
  for (size_t k = 0; k < fs.size(); ++k) {
    WARN(fs[k].text << ": holds in " << held[k] << " of " << solved);
    if (*fs[k].measured)
      CHECK(held[k] >= 0.5 * solved);
    else
      CHECK(held[k] <= 0.5 * solved);
  }
}
