// `sinew batch` and `sinew merge`: registration with CLI11 and the entry points (main.cpp).
#pragma once
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/session.hpp"
#include "report/engine_names.hpp"

namespace sinew::cli {

struct BatchArgs {
  CommonOptions common;  ///< --set (fixed for every run), --variant selections, solver knobs
  std::vector<std::string> files;
  std::vector<std::string> params;  ///< --param NAME=LIST|RANGE|DISTRIBUTION
  size_t sample = 0;                ///< points drawn from the distribution params
  uint64_t seed = 0;
  std::vector<std::string> cases;
  std::string solver = "newton";
  std::string format = "csv";  ///< csv | jsonl
  std::string table;           ///< --table NAME (a `run --csv-table` name); empty: tensions
  std::string output;          ///< empty or "-": stdout
  unsigned jobs = 0;           ///< 0: std::thread::hardware_concurrency()
  std::string shard;           ///< K/N
  bool resume = false;
  bool no_progress = false;
  std::string progress = "auto";  ///< auto | bar | log | json | none
  double progress_interval = 10;  ///< seconds between log/json lines
  bool dry_run = false;
  std::string spec;         ///< a JSON batch spec file
  CLI::App* app = nullptr;  ///< to tell options given on the command line from defaults
};
CLI::App* add_batch(CLI::App& app, BatchArgs& args);
int run_batch(BatchArgs& args);

struct MergeArgs {
  std::string output;
  std::vector<std::string> shards;
};
CLI::App* add_merge(CLI::App& app, MergeArgs& args);
int run_merge(const MergeArgs& args);

}  // namespace sinew::cli
