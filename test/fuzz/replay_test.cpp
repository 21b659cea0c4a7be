// Replays every input in test/fuzz/regressions/ (inputs that once crashed or hung a fuzzer)
// and test/fuzz/corpus/ (the seed corpus) through the parser and the whole compiler. Built
// with the ordinary compiler, so the normal test suite (and its ASan run) keeps them fixed.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test/fuzz/fuzz_inputs.hpp"
#include "test/fuzz/tree_dump.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> inputs_in(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().filename() != "README.md") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const fs::path kFuzzDir = fs::path(SINEW_SOURCE_DIR) / "test" / "fuzz";

}  // namespace

TEST_CASE("seed corpus is present and parses without crashing", "[fuzz]") {
  const auto files = inputs_in(kFuzzDir / "corpus");
  REQUIRE(files.size() >= 5);
  size_t clean = 0;
  for (const auto& path : files) {
    INFO(path.string());
    const std::string text = read_bytes(path);
    if (sinew::fuzz::parse_input(text)) ++clean;
    sinew::fuzz::compile_input(text);
    sinew::fuzz::pipeline_input(text);
  }
  // The seeds are mostly real models: most of them must parse cleanly, or the corpus is stale.
  CHECK(clean * 2 >= files.size());
}

TEST_CASE("every regression input returns normally", "[fuzz]") {
  const auto files = inputs_in(kFuzzDir / "regressions");
  for (const auto& path : files) {
    INFO(path.string());
    const std::string text = read_bytes(path);
    sinew::fuzz::parse_input(text);
    sinew::fuzz::compile_input(text);
    sinew::fuzz::pipeline_input(text);
    SUCCEED();
  }
}

TEST_CASE("the fast path and the grammar build the same tree for every corpus and regression input",
          "[fuzz]") {
  auto files = inputs_in(kFuzzDir / "corpus");
  for (const auto& path : inputs_in(kFuzzDir / "regressions")) files.push_back(path);
  for (const auto& path : files) {
    INFO(path.string());
    CHECK(sinew::fuzz::fast_path_mismatch(read_bytes(path)).empty());
  }
}

TEST_CASE("hand-written hostile inputs return normally", "[fuzz]") {
  const std::vector<std::string> inputs = {
      "",
      std::string(1, '\0'),
      "\xEF\xBB\xBF",
      "J1 = JOINT",
      "J1 = JOINT 0 0 0 1 /",
      std::string(200, '('),
      std::string(5000, '{'),
      "for i in 1..1000000000 { J[i] = JOINT i 0 0 1 }",
      "let a = 1e308 * 1e308\nJ1 = JOINT a a a 1",
      "J1 = JOINT 0 0 0 1\nJ1 = BONE J1 J1 0 0 0",
      "\xff\xfe\x00\x41",
  };
  for (const auto& text : inputs) {
    INFO(text.substr(0, 40));
    sinew::fuzz::parse_input(text);
    sinew::fuzz::compile_input(text);
    sinew::fuzz::pipeline_input(text);
    SUCCEED();
  }
}
