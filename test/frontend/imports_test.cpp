// import: files relative to the importer, each once; cycles and missing files reported.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "test/frontend/helpers.hpp"

using namespace sinew;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("sinew_import_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
}  // namespace

TEST_CASE("an imported file is elaborated once and its names are visible") {
  fs::path d = temp_dir("once");
  write(d / "parts.sinew", "let L = 10 mm\nA = JOINT 0 0 0 1\n");
  write(d / "main.sinew",
        "import \"parts.sinew\"\nimport \"parts.sinew\"\nB = JOINT L 0 0 1\nT = TENDON A B L 1e9 "
        "0.5\n");
  support::SourceManager sm;
  support::DiagnosticEngine diags(sm);
  auto m = frontend::compile_file((d / "main.sinew").string(), sm, diags);
  INFO(support::render_text_all(diags.sorted(), sm));
  REQUIRE(m);
  CHECK(m->nodes.size() == 2);
}

TEST_CASE("an import cycle is reported with the chain") {
  fs::path d = temp_dir("cycle");
  write(d / "a.sinew", "import \"b.sinew\"\n");
  write(d / "b.sinew", "import \"a.sinew\"\n");
  support::SourceManager sm;
  support::DiagnosticEngine diags(sm);
  auto m = frontend::compile_file((d / "a.sinew").string(), sm, diags);
  CHECK_FALSE(m);
  REQUIRE(diags.error_count() == 1);
  CHECK(support::code_info(diags.diagnostics()[0].code).code == "E0351");
  std::string text = support::render_text_all(diags.sorted(), sm);
  CHECK(text.find("b.sinew") != std::string::npos);
}

TEST_CASE("a missing import and an unknown stdlib module are E0350") {
  test::Compiled c;
  test::compile_text(c, "import \"no/such/file.sinew\"\nimport no_such_module\n");
  CHECK(c.codes() == std::vector<std::string>{"E0350", "E0350"});
}

TEST_CASE("errors inside an imported file name that file and the import") {
  fs::path d = temp_dir("err");
  write(d / "bad.sinew", "A = JOINT 0 0 0 -1\n");
  write(d / "main.sinew", "import \"bad.sinew\"\n");
  support::SourceManager sm;
  support::DiagnosticEngine diags(sm);
  CHECK_FALSE(frontend::compile_file((d / "main.sinew").string(), sm, diags));
  std::string text = support::render_text_all(diags.sorted(), sm);
  INFO(text);
  CHECK(text.find("bad.sinew:1") != std::string::npos);
  CHECK(text.find("imported here") != std::string::npos);
}
