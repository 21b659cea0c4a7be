// Shared by the extensor tests: the example model compiled with variants and params, solved
// in the paper's cases. Units: N, mm.
#pragma once
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "apps/sinew/compare_findings.hpp"
#include "apps/sinew/compare_run.hpp"
#include "engine/pipeline.hpp"
#include "engine/session.hpp"

namespace sinew::extensor_test {

using cli::compare::ModelRun;

inline const char* const kModel = SINEW_SOURCE_DIR "/studies/extensor/finger.sinew";

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The paper's findings as the study states them (studies/extensor/findings.json).
inline std::vector<cli::compare::Finding> paper_findings() {
  cli::compare::FindingsError e;
  auto f = cli::compare::parse_findings(
      read_text(SINEW_SOURCE_DIR "/studies/extensor/findings.json"), e);
  INFO(e.message);
  REQUIRE(f);
  return *f;
}

inline std::vector<cli::compare::ReferenceRow> paper() {
  std::ifstream in(SINEW_SOURCE_DIR "/studies/extensor/paper_table.csv");
  std::stringstream s;
  s << in.rdbuf();
  cli::compare::ReferenceError e;
  auto rows = cli::compare::parse_reference(s.str(), e);
  REQUIRE(rows);
  return *rows;
}

// Compiles the model with `variants` and `sets` (NAME=VALUE) through the engine's pipeline, as
// `sinew compare --model1 ... --model1-set ...` does; fails the test on any error.
inline ir::Model compile(const std::vector<std::string>& variants,
                         const std::vector<std::string>& sets = {}) {
  engine::Session session;
  engine::CommonOptions common;
  common.variants = variants;
  common.sets = sets;
  auto options = engine::compile_options(common, session);
  REQUIRE(options);
  auto model = engine::compile_and_verify(kModel, *options, session);
  INFO("diagnostics: " << session.diags().diagnostics().size());
  REQUIRE(model);
  return std::move(*model);
}

inline ModelRun solve(const std::vector<std::string>& variants, runtime::SolverKind solver,
                      double relax_threshold_N = 0.25, const std::vector<std::string>& sets = {}) {
  runtime::SolverOptions o;
  o.solver = solver;
  o.threshold = relax_threshold_N;
  return cli::compare::solve_reference_cases(compile(variants, sets), paper(), o, "radial");
}

inline const std::vector<std::string> kModel1 = {"topology=winslow"};
inline const std::vector<std::string> kModel2 = {"topology=garcia_elias", "layout=m2a"};
inline const std::vector<std::string> kModel2b = {"topology=garcia_elias", "layout=m2b"};

// The placements calibrated on Case I (studies/extensor/calibrated.json) as NAME=VALUE sets.
inline std::vector<std::string> calibrated_sets() {
  std::ifstream in(SINEW_SOURCE_DIR "/studies/extensor/calibrated.json");
  REQUIRE(in);
  nlohmann::json j = nlohmann::json::parse(in);
  std::vector<std::string> sets;
  for (const auto& [name, bounds] : j.at("bounds").items()) {
    double v = j.at("calibrated").at(name).get<double>();
    std::string unit = bounds.at(2).get<std::string>();
    sets.push_back(name + "=" + std::to_string(v) + unit);
  }
  return sets;
}

}  // namespace sinew::extensor_test
