// From a batch request (command line and spec file) to a Plan. Each file is compiled once
// with its defaults ("discovery") to list its variants and check that every --param names one
// of its params and every --case one of its cases, so mistakes stop the batch before it runs.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "batch/batch_plan.hpp"
#include "engine/session.hpp"
#include "report/engine_names.hpp"

namespace sinew::cli::batch {

/// An option's text with the span that diagnostics point at.
struct Text {
  std::string value;
  support::Span span;
};

struct Request {
  std::vector<Text> files;
  std::vector<Text> params;    ///< NAME=VALUES (batch_params.hpp)
  std::vector<Text> variants;  ///< `all`, `NAME=all` or `NAME=A,B`
  std::vector<Text> sets;      ///< NAME=VALUE for every run
  std::vector<Text> cases;
  size_t samples = 0;
  uint64_t seed = 0;
  std::string solver = "newton";
  double threshold = 0.25, under_relaxation = 0.5;  ///< N; fraction (relax)
  double tolerance = 1e-9;                          ///< N (newton)
  int max_iterations = 0;
  size_t expansion_limit = 10'000'000;  ///< statements (--expansion-limit)
  size_t memory_limit_mib = 512;        ///< MiB (--memory-limit)
};

/// Reports every mistake it finds (E0005, E0020) and returns nullopt if there was one.
std::optional<Plan> make_plan(const Request& request, Session& session);

/// Runs above this are refused (E0020): a batch this large is a typo.
inline constexpr size_t kMaxRuns = 100'000'000;

}  // namespace sinew::cli::batch
