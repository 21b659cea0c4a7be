// `sinew compare` (two solved models against a reference table, a study's findings on it, and
// their robustness under perturbed params) and `sinew svg` (a solved network as a picture).
// main.cpp constructs one CompareCommands on its CLI::App and dispatches to it when parsed.
#pragma once
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/session.hpp"
#include "report/engine_names.hpp"

namespace sinew::cli {

struct CompareArgs {
  CommonOptions common;                         ///< --set / --variant apply to both models
  std::vector<std::string> files;               ///< one model with two variants, or two files
  std::string reference;                        ///< the published table (CSV)
  std::string findings;                         ///< the study's findings (JSON), optional
  std::vector<std::string> model1{}, model2{};  ///< --model1 NAME=VALUE: variants
  std::vector<std::string> model1_sets{}, model2_sets{};  ///< --model1-set NAME=VALUE: params
  std::string side = "radial";  ///< side of a mirrored pair the table reports
  std::string solver = "newton";
  std::string format = "table";  ///< table | csv | json | svg (the chart)
  std::string output;
  // Robustness: --samples N perturbs every --perturb param by a uniform offset in
  // [-amplitude, +amplitude] mm (seeded), and counts how often each finding holds.
  std::vector<std::string> perturb;
  int samples = 0;
  double amplitude = 2.0;  ///< mm
  uint64_t seed = 1;
};

struct SvgArgs {
  CommonOptions common;
  std::string file;
  std::string case_name;  ///< empty: the first case (or the model's default)
  std::string inputs;     ///< "EC=25 DI=25 PI=25": make the case when the model has none
  std::string side = "radial";
  std::string solver = "newton";
  std::string title;
  std::string output;
};

int run_compare(const CompareArgs& args);
int run_svg(const SvgArgs& args);

class CompareCommands {
 public:
  explicit CompareCommands(CLI::App& app);
  CompareCommands(const CompareCommands&) = delete;
  CompareCommands& operator=(const CompareCommands&) = delete;
  bool parsed() const { return compare_cmd_->parsed() || svg_cmd_->parsed(); }
  int run() const { return compare_cmd_->parsed() ? run_compare(compare_) : run_svg(svg_); }

 private:
  CompareArgs compare_;
  SvgArgs svg_;
  CLI::App* compare_cmd_ = nullptr;
  CLI::App* svg_cmd_ = nullptr;
};

}  // namespace sinew::cli
