#include "engine/warning_flags.hpp"

#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "report/output.hpp"

using namespace sinew;

namespace {
// The first warning-severity code in the registry (lint codes), so the test follows the registry.
const support::CodeInfo& some_warning() {
  for (const auto& info : support::all_codes())
    if (info.default_severity == support::Severity::warning) return info;
  FAIL("the registry has no warning code");
  return support::all_codes().front();
}
}  // namespace

TEST_CASE("-W flags become a severity policy", "[cli][warnings]") {
  engine::Session session;
  const auto& w = some_warning();
  auto policy = engine::parse_warning_flags(
      {"error", "no-" + std::string(w.code), "error=" + std::string(w.name)}, session);
  REQUIRE(policy);
  CHECK(policy->warnings_as_errors);
  REQUIRE(policy->overrides.size() == 2);
  CHECK(policy->overrides[0].first == w.id);
  CHECK_FALSE(policy->overrides[0].second.has_value());
  CHECK(policy->overrides[1].second == support::Severity::error);
  CHECK(session.diags().diagnostics().empty());
}

TEST_CASE("an unknown -W name is a usage error with a did-you-mean", "[cli][warnings]") {
  engine::Session session;
  auto policy = engine::parse_warning_flags({"no-file-not-fuond"}, session);
  CHECK_FALSE(policy);
  REQUIRE(session.diags().diagnostics().size() == 1);
  const auto& d = session.diags().diagnostics()[0];
  CHECK(d.code == support::Code::unknown_warning_flag);
  CHECK(d.message == "unknown diagnostic `file-not-fuond` in `-Wno-file-not-fuond`");
  CHECK(d.children.at(0).message == "did you mean `file-not-found`?");
  CHECK(session.exit_code() == engine::kUsage);
}

TEST_CASE("-o writes the whole file or nothing", "[cli][output]") {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "sinew_output_test";
  fs::create_directories(dir);
  engine::Session session;
  std::string target = (dir / "out.json").string();
  REQUIRE(cli::write_output("{\"a\": 1}\n", target, session));
  std::ifstream in(target);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  CHECK(text == "{\"a\": 1}\n");
  CHECK_FALSE(cli::write_output("x", (dir / "missing" / "out.json").string(), session));
  CHECK_FALSE(cli::write_output("x", dir.string(), session));
  CHECK(session.diags().diagnostics().size() == 2);
  CHECK(session.diags().diagnostics()[0].code == support::Code::output_unwritable);
  CHECK(session.exit_code() == engine::kUsage);
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  CHECK(files == 1);  // no temporary left behind
  fs::remove_all(dir);
}

TEST_CASE("-o never writes through a symlink planted at a temporary's name", "[cli][output]") {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("sinew_output_link_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path victim = dir / "victim.txt", target = dir / "out.json";
  std::ofstream(victim) << "precious\n";
  // The name the old write_replacing used (PATH.tmp-PID), and one with this process's PID.
  fs::create_symlink(victim, target.string() + ".tmp-" + std::to_string(::getpid()));
  engine::Session session;
  REQUIRE(cli::write_output("{}\n", target.string(), session));
  std::ifstream in(victim);
  CHECK(std::string((std::istreambuf_iterator<char>(in)), {}) == "precious\n");
  std::ifstream out(target);
  CHECK(std::string((std::istreambuf_iterator<char>(out)), {}) == "{}\n");
  fs::remove_all(dir);
}

TEST_CASE("concurrent -o writes of one file all succeed, and one whole text wins",
          "[cli][output]") {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("sinew_output_race_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string target = (dir / "m.sinew").string();
  constexpr int kWriters = 8;
  std::vector<std::string> texts;
  for (int i = 0; i < kWriters; ++i) texts.push_back(std::string(200000, char('a' + i)) + "\n");
  std::vector<int> ok(kWriters, 0);
  for (int round = 0; round < 5; ++round) {
    std::vector<std::thread> threads;
    for (int i = 0; i < kWriters; ++i)
      threads.emplace_back([&, i] {
        engine::Session session;
        ok[i] = cli::write_output(texts[i], target, session);
      });
    for (auto& t : threads) t.join();
    for (int i = 0; i < kWriters; ++i) CHECK(ok[i] == 1);
    std::ifstream in(target);
    const std::string got((std::istreambuf_iterator<char>(in)), {});
    CHECK(std::find(texts.begin(), texts.end(), got) != texts.end());
  }
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  CHECK(files == 1);  // no temporary left behind
  fs::remove_all(dir);
}
