// newton's kept set-up (runtime/setup_cache.hpp) against a set-up built per solve, on every
// model the repository has (examples, the extensor study, the golden tests' models): each
// case solved with one cache shared by all of them equals the fresh solve field by field,
// doubles compared with ==, whatever the case's status (mechanisms and failures included).
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>

#include "engine/pipeline.hpp"
#include "engine/session.hpp"
#include "runtime/setup_cache.hpp"
#include "test/runtime/identical.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> models() {
  std::vector<fs::path> out;
  for (const char* dir : {"examples", "studies", "test/golden"})
    for (const auto& e : fs::recursive_directory_iterator(fs::path(SINEW_SOURCE_DIR) / dir))
      if (e.path().extension() == ".sinew" && e.file_size() < 64 * 1024) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::optional<sinew::ir::CaseId>> cases_of(const sinew::ir::Model& m) {
  std::vector<std::optional<sinew::ir::CaseId>> out;
  for (size_t i = 0; i < m.cases.size(); ++i) out.emplace_back(sinew::ir::CaseId(int32_t(i)));
  if (out.empty()) out.emplace_back(std::nullopt);
  return out;
}

}  // namespace

TEST_CASE("every model's cases solve the same on a kept set-up as on their own", "[batch][setup]") {
  sinew::runtime::SetupCache cache(4096);  // keeps every shape: built() == shapes()
  const sinew::runtime::SolverOptions options;
  size_t solved = 0, compiled = 0;
  for (const fs::path& path : models()) {
    sinew::engine::Session session;
    const auto model = sinew::engine::compile_and_verify(path.string(), {}, session);
    if (!model) continue;  // the golden tests' compile errors
    ++compiled;
    for (const auto& which : cases_of(*model)) {
      INFO(path.string() << " case " << (which ? which->value : -1));
      const auto fresh = sinew::runtime::solve_case(*model, which, options);
      const auto kept = sinew::runtime::solve_case(*model, which, options, &cache);
      const auto again = sinew::runtime::solve_case(*model, which, options, &cache);
      sinew::test::require_identical(fresh, kept);
      sinew::test::require_identical(fresh, again);
      ++solved;
    }
  }
  CHECK(compiled > 40);
  CHECK(cache.built() + cache.reused() == 2 * solved);
  CHECK(cache.reused() >= solved);  // each case's second solve at least
  CHECK(cache.built() == cache.shapes());
}
