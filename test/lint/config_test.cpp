// The project lint config (cli/lint_config.cpp): discovery, parsing, and precedence under -W.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "engine/lint_config.hpp"

namespace fs = std::filesystem;
using sinew::support::Code;
using sinew::support::Severity;

namespace {

struct TempTree {
  fs::path root;
  TempTree() {
    root = fs::temp_directory_path() / ("sinew-lint-config-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(reinterpret_cast<uintptr_t>(this)));
    fs::create_directories(root / "a" / "b");
  }
  ~TempTree() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  void write(const fs::path& rel, const std::string& text) const {
    std::ofstream(root / rel) << text;
  }
};

std::optional<Severity> level_of(const sinew::support::SeverityPolicy& p, Code c, bool* found) {
  std::optional<Severity> out;
  *found = false;
  for (const auto& [code, sev] : p.overrides)
    if (code == c) *found = true, out = sev;
  return out;
}

}  // namespace

TEST_CASE("the nearest config is found from the model's folder upward") {
  TempTree t;
  t.write("a/b/m.sinew", "");
  auto none = sinew::engine::find_lint_config((t.root / "a/b/m.sinew").string());
  bool ours = none && none->find(t.root.string()) == 0;  // one above the temp folder is not ours
  CHECK(!ours);
  t.write(".sinew-lint.json", "{}");
  auto found = sinew::engine::find_lint_config((t.root / "a/b/m.sinew").string());
  REQUIRE(found);
  CHECK(fs::path(*found) == t.root / ".sinew-lint.json");
  t.write("a/.sinew-lint.json", "{}");
  CHECK(fs::path(*sinew::engine::find_lint_config((t.root / "a/b/m.sinew").string())) ==
        t.root / "a/.sinew-lint.json");
}

TEST_CASE("rules by code or name; bad entries are reported and skipped") {
  TempTree t;
  t.write(".sinew-lint.json", R"({
  "sinew_lint_version": 1,
  "rules": {"W1003": "off", "stiffness-outlier": "error", "orphan-nodes": "off",
            "first-order-mechanism": "loud", "E0201": "off"},
  "warnings_as_errors": true,
  "colour": "red"
})");
  sinew::support::SourceManager sm;
  sinew::support::DiagnosticEngine diags(sm);
  auto p = sinew::engine::load_lint_config((t.root / ".sinew-lint.json").string(), sm, diags);
  bool found = false;
  CHECK(!level_of(p, Code::lint_single_strand_node, &found));
  CHECK(found);
  CHECK(level_of(p, Code::lint_stiffness_outlier, &found) == Severity::error);
  level_of(p, Code::lint_mechanism, &found);
  CHECK(!found);
  CHECK(p.warnings_as_errors);
  std::string msgs;
  for (const auto& d : diags.sorted())
    msgs += std::string(sinew::support::code_info(d.code).code) + " " + d.message + "\n";
  INFO(msgs);
  CHECK(msgs.find("W1017 unknown lint code `orphan-nodes`") != std::string::npos);
  CHECK(msgs.find("W1017 unknown lint code `E0201`") != std::string::npos);
  CHECK(msgs.find("W1018 the level of `first-order-mechanism`") != std::string::npos);
  CHECK(msgs.find("W1018 unknown or ill-typed key `colour`") != std::string::npos);
  for (const auto& d : diags.diagnostics()) REQUIRE(d.primary());  // every one has a caret
}

TEST_CASE("invalid JSON is one warning and an empty policy") {
  TempTree t;
  t.write(".sinew-lint.json", "{\"rules\": ");
  sinew::support::SourceManager sm;
  sinew::support::DiagnosticEngine diags(sm);
  auto p = sinew::engine::load_lint_config((t.root / ".sinew-lint.json").string(), sm, diags);
  CHECK(p.overrides.empty());
  REQUIRE(diags.diagnostics().size() == 1);
  CHECK(diags.diagnostics()[0].code == Code::lint_bad_config);
}

TEST_CASE("the command line wins over the config") {
  sinew::support::SeverityPolicy config, cli;
  config.overrides.push_back({Code::lint_mechanism, std::nullopt});
  config.overrides.push_back({Code::lint_orphan_node, Severity::error});
  cli.overrides.push_back({Code::lint_mechanism, Severity::warning});
  auto merged = sinew::engine::merge_policies(config, cli);
  bool found = false;
  CHECK(level_of(merged, Code::lint_mechanism, &found) == Severity::warning);
  CHECK(level_of(merged, Code::lint_orphan_node, &found) == Severity::error);
  // and the engine applies it so: the config's "off" does not shadow the -W
  sinew::support::SourceManager sm;
  sinew::support::DiagnosticEngine diags(sm);
  diags.set_policy(merged);
  diags.emit_global(Code::lint_mechanism, "m");
  CHECK(diags.warning_count() == 1);
}

TEST_CASE("a config is read once for many models") {
  TempTree t;
  t.write(".sinew-lint.json", R"({"rules": {"nope": "off"}})");
  sinew::support::SourceManager sm;
  sinew::support::DiagnosticEngine diags(sm);
  sinew::engine::LintConfigs configs;
  configs.policy_for((t.root / "a/x.sinew").string(), {}, sm, diags);
  configs.policy_for((t.root / "a/b/y.sinew").string(), {}, sm, diags);
  CHECK(diags.diagnostics().size() == 1);
}
