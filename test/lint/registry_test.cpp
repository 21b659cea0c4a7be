// Every lint code is registered once, is a warning, and has its page for `sinew explain`.
// (Also catches a stale build: the enum and the registry must agree.)
#include <catch2/catch.hpp>
#include <filesystem>
#include <set>

#include "support/diagnostics.hpp"

TEST_CASE("lint codes: W1xxx warnings, unique, each with docs/diagnostics/<CODE>.md") {
  using sinew::support::all_codes;
  std::set<std::string_view> codes, names;
  size_t lint = 0;
  for (const auto& info : all_codes()) {
    CHECK(&sinew::support::code_info(info.id) == &info);
    CHECK(codes.insert(info.code).second);
    CHECK(names.insert(info.name).second);
    if (!info.code.starts_with("W1")) continue;
    ++lint;
    INFO(info.code);
    CHECK(info.default_severity == sinew::support::Severity::warning);
    CHECK(!info.summary.empty());
    CHECK(std::filesystem::exists(std::filesystem::path(SINEW_SOURCE_DIR) / "docs" / "diagnostics" /
                                  (std::string(info.code) + ".md")));
  }
  CHECK(lint == 19);
  CHECK(sinew::support::code_info(sinew::support::Code::lint_orphan_node).code == "W1001");
  CHECK(sinew::support::code_info(sinew::support::Code::lint_bad_config).code == "W1018");
}
