// The paper's findings (its text and table, EXTENSOR.md §1), each a predicate checked first on
// the published numbers (so the expectation comes from the paper, not from sinew) and then on
// sinew's tensions at the geometry calibrated on Case I (examples/extensor/calibrated.json).
// The findings sinew does not reproduce are listed as such: a change either way fails here,
// so docs/extensor.md's table ("The paper's findings") stays true. Units: N.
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

namespace {

// The table's values of one column pair (published or simulated): T(case, element, model).
struct Values {
  std::map<std::string, std::array<double, 2>> t;  // "case/element" -> (model 1, model 2), N
  std::map<std::string, double> effect;            // case -> mean |% change|
  double operator()(const std::string& c, const std::string& e, int model) const {
    return t.at(c + "/" + e)[model - 1];
  }
};

Values values(const cli::compare::Table& table, bool published) {
  Values v;
  for (const auto& r : table.rows) {
    auto a = published ? r.paper1 : r.model1;
    auto b = published ? r.paper2 : r.model2;
    REQUIRE(a);
    REQUIRE(b);
    v.t[r.case_name + "/" + r.element] = {*a, *b};
  }
  for (const auto& c : table.cases) {
    auto e = published ? c.paper_effect : c.effect;
    REQUIRE(e);
    v.effect[c.case_name] = *e;
  }
  return v;
}

struct Finding {
  const char* text;
  std::function<bool(const Values&)> holds;
  bool sinew_holds;  // measured on the calibrated geometry (docs/extensor.md)
};

double pct(const Values& v, const std::string& c, const std::string& e) {
  return (v(c, e, 2) - v(c, e, 1)) / v(c, e, 1) * 100;
}

bool slack(double t) { return t < 0.05; }

const std::vector<std::string> kLateral = {"AF", "FE", "GC", "GF"};

std::vector<Finding> findings() {
  return {
      {"Case I: BC of Model 2 carries at least twice AC of Model 1 (paper 21.8 / 5.4 N)",
       [](const Values& v) { return v("I", "AC/BC", 2) >= 2 * v("I", "AC/BC", 1); }, true},
      {"Case I: the central band (AC/BC) changes most of all elements (paper +305 %)",
       [](const Values& v) {
         for (const char* e : {"CD", "EH", "AF", "FE", "GC", "GF"})
           if (std::abs(pct(v, "I", e)) >= std::abs(pct(v, "I", "AC/BC"))) return false;
         return true;
       },
       true},
      {"Case I: Model 2 lowers GC by more than half (paper -72.8 %)",
       [](const Values& v) { return pct(v, "I", "GC") < -50; }, true},
      {"Case I: Model 2 lowers AF, FE and EH (paper -50, -33, -33 %)",
       [](const Values& v) {
         return pct(v, "I", "AF") < 0 && pct(v, "I", "FE") < 0 && pct(v, "I", "EH") < 0;
       },
       true},
      {"the topology effect is largest in Case I and smallest in Case III (paper 74, 50, 14 %)",
       [](const Values& v) {
         return v.effect.at("I") > v.effect.at("II") && v.effect.at("II") > v.effect.at("III");
       },
       true},
      {"Case III: the two models differ (mean |change| > 1 %; paper 13.6 %)",
       [](const Values& v) { return v.effect.at("III") > 1.0; }, false},
      {"Model 1, Case II: AC is slack while AF carries load (paper 0.0 and 3.4 N)",
       [](const Values& v) { return slack(v("II", "AC/BC", 1)) && v("II", "AF", 1) > 0.5; }, false},
      {"the only slack element of the table is Model 1's AC in Case II",
       [](const Values& v) {
         for (const auto& [key, t] : v.t)
           for (int m : {1, 2})
             if (slack(t[m - 1]) != (key == "II/AC/BC" && m == 1)) return false;
         return true;
       },
       false},
      {"Case II: Model 2's BC carries the interossei into the central band (> 5 N; paper 12.7)",
       [](const Values& v) { return v("II", "AC/BC", 2) > 5; }, true},
      {"Model 1, Case II: the terminal slip carries more than the central one (EH > CD; paper "
       "26.1 > 18.9 N)",
       [](const Values& v) { return v("II", "EH", 1) > v("II", "CD", 1); }, false},
      {"Model 2, Case II: the central slip carries more than the terminal one (CD > EH; paper "
       "19.7 > 12.1 N)",
       [](const Values& v) { return v("II", "CD", 2) > v("II", "EH", 2); }, true},
      {"Case I: the central slip carries more than the terminal one in both models (paper CD/EH "
       "1.17 and 1.58)",
       [](const Values& v) {
         return v("I", "CD", 1) > v("I", "EH", 1) && v("I", "CD", 2) > v("I", "EH", 2);
       },
       true},
      {"Case III: CD carries over twice EH in both models (paper 3.35 and 2.84)",
       [](const Values& v) {
         return v("III", "CD", 1) > 2 * v("III", "EH", 1) &&
                v("III", "CD", 2) > 2 * v("III", "EH", 2);
       },
       false},
      {"Cases I and II: Model 2 lowers every lateral element (AF, FE, GC, GF)",
       [](const Values& v) {
         for (const char* c : {"I", "II"})
           for (const auto& e : kLateral)
             if (slack(v(c, e, 1)) || !(v(c, e, 2) < v(c, e, 1))) return false;
         return true;
       },
       false},
      {"the two slips carry less than the 75 N of the inputs in Case I (paper 59.8 / 47.7 N)",
       [](const Values& v) {
         return v("I", "CD", 1) + v("I", "EH", 1) < 75 && v("I", "CD", 2) + v("I", "EH", 2) < 75;
       },
       true},
  };
}

}  // namespace

TEST_CASE("calibrated.json was fitted to Case I only, inside its bounds") {
  std::ifstream in(SINEW_SOURCE_DIR "/examples/extensor/calibrated.json");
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
  const Values published = values(table, true), simulated = values(table, false);
  for (const auto& f : findings()) {
    INFO(f.text);
    CHECK(f.holds(published));  // every finding is the paper's
    CHECK(f.holds(simulated) == f.sinew_holds);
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
  const auto fs = findings();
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
    const Values v = values(cli::compare::compare_runs(ref, m1, m2), false);
    for (size_t k = 0; k < fs.size(); ++k) held[k] += fs[k].holds(v) ? 1 : 0;
  }
  CHECK(solved == samples);
  for (size_t k = 0; k < fs.size(); ++k) {
    WARN(fs[k].text << ": holds in " << held[k] << " of " << solved);
    if (fs[k].sinew_holds)
      CHECK(held[k] >= 0.5 * solved);
    else
      CHECK(held[k] <= 0.5 * solved);
  }
}
