#include "support/render.hpp"

#include <catch2/catch.hpp>

using namespace sinew::support;

namespace {
struct Fixture {
  SourceManager sm;
  FileId f = sm.add("m.sinew", "J1 = JOINT 0 0 0 1\nJ9 = TENDON J12 J13 17.11 1e9 0.5\n");
  DiagnosticEngine e{sm};
  Fixture() {
    e.emit(Code::unknown_joint, {f, 35, 38}, "unknown joint `J13`", "not defined")
        .help("did you mean `J12`?");
  }
};
}  // namespace

TEST_CASE("text rendering shows location, source line, caret and help") {
  Fixture fx;
  std::string text = render_text(fx.e.diagnostics()[0], fx.sm);
  CHECK(text ==
        "error[E0201]: unknown joint `J13`\n"
        " --> m.sinew:2:17\n"
        "  |\n"
        "2 | J9 = TENDON J12 J13 17.11 1e9 0.5\n"
        "  |                 ^^^ not defined\n"
        "  |\n"
        "  = help: did you mean `J12`?\n");
}

TEST_CASE("a 100 kB line is windowed around the caret") {
  SourceManager sm;
  std::string line(100000, 'x');
  FileId f = sm.add("long.sinew", line);
  DiagnosticEngine e(sm);
  e.emit(Code::syntax_error, {f, 50000, 50001}, "boom");
  std::string text = render_text(e.diagnostics()[0], sm);
  CHECK(text.size() < 1000);
  CHECK(text.find("...") != std::string::npos);
}

TEST_CASE("JSON rendering follows the CLI.md schema") {
  Fixture fx;
  std::string json = render_json(fx.e.diagnostics(), fx.sm);
  CHECK(json.find("\"sinew_diagnostics_version\": 1") != std::string::npos);
  CHECK(json.find("\"code\": \"E0201\"") != std::string::npos);
  CHECK(json.find("\"line_start\": 2") != std::string::npos);
  CHECK(json.find("\"column_start\": 17") != std::string::npos);
  CHECK(json.find("\"column_end\": 20") != std::string::npos);
  CHECK(json.find("\"message\": \"did you mean `J12`?\"") != std::string::npos);
}

TEST_CASE("SARIF rendering has one run, rules from the registry and code-point columns") {
  Fixture fx;
  std::string sarif = render_sarif(fx.e.diagnostics(), fx.sm, "0.1.0");
  CHECK(sarif.find("\"version\": \"2.1.0\"") != std::string::npos);
  CHECK(sarif.find("\"columnKind\": \"unicodeCodePoints\"") != std::string::npos);
  CHECK(sarif.find("\"ruleId\": \"E0201\"") != std::string::npos);
  CHECK(sarif.find("\"startColumn\": 17") != std::string::npos);
}

TEST_CASE("SARIF lists only the rules its results use; ruleIndex points into that list") {
  Fixture fx;
  fx.e.emit(Code::syntax_error, {fx.f, 0, 2}, "boom");
  std::string sarif = render_sarif(fx.e.sorted(), fx.sm, "0.1.0");
  CHECK(sarif.find("\"id\": \"E0100\"") != std::string::npos);
  CHECK(sarif.find("\"id\": \"E0201\"") != std::string::npos);
  CHECK(sarif.find("\"id\": \"E0001\"") == std::string::npos);  // not used here
  CHECK(sarif.find("\"id\": \"E0100\"") < sarif.find("\"id\": \"E0201\""));
  const size_t result = sarif.find("\"ruleId\": \"E0201\"");
  REQUIRE(result != std::string::npos);
  const size_t index = sarif.find("\"ruleIndex\":", result);
  REQUIRE(index != std::string::npos);
  CHECK(sarif.compare(index, 14, "\"ruleIndex\": 1") == 0);
}

TEST_CASE("labels on one source line share it: the line is shown once") {
  SourceManager sm;
  FileId f = sm.add("u.sinew", "let a = 25 mm + 3 N\n");
  DiagnosticEngine e(sm);
  e.emit(Code::unit_mismatch, {f, 8, 19}, "cannot add a force to a length", "incompatible")
      .label({f, 8, 13}, "a length")
      .label({f, 16, 19}, "a force");
  CHECK(render_text(e.diagnostics()[0], sm) ==
        "error[E0301]: cannot add a force to a length\n"
        " --> u.sinew:1:9\n"
        "  |\n"
        "1 | let a = 25 mm + 3 N\n"
        "  |         ^^^^^^^^^^^ incompatible\n"
        "  |         ----- a length\n"
        "  |                 --- a force\n");
}

TEST_CASE("JSON and SARIF stay UTF-8 and give valid URIs for any file name") {
  CHECK(valid_utf8("caf\xC3\xA9") == "caf\xC3\xA9");
  CHECK(valid_utf8("a\xFF-b") == "a\xEF\xBF\xBD-b");
  CHECK(valid_utf8("\xC3") == "\xEF\xBF\xBD");  // truncated sequence
  CHECK(valid_utf8("\xED\xA0\x80") == "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a surrogate
  SourceManager sm;
  FileId f = sm.add("/abs/my dir/m\xFF.sinew", "J = JOINT 0 0 0 1\n");
  DiagnosticEngine e(sm);
  e.emit(Code::lint_orphan_node, {f, 0, 1}, "node `J` in m\xFF.sinew", "here");
  std::string sarif = render_sarif(e.diagnostics(), sm, "test");
  CHECK(sarif.find("\"uri\": \"file:///abs/my%20dir/m%FF.sinew\"") != std::string::npos);
  CHECK(sarif.find("\xFF") == std::string::npos);
  CHECK(render_json(e.diagnostics(), sm).find("\xFF") == std::string::npos);
}

TEST_CASE("a byte that is not UTF-8 is shown as U+FFFD and the caret still lines up") {
  SourceManager sm;
  // A Latin-1 `é` (0xE9) in a comment, a stray continuation byte (0x80) after it.
  FileId f = sm.add("f.sinew", "A = JOINT 1 0 0 1 % caf\xE9\x80 x\n");
  DiagnosticEngine e(sm);
  e.emit(Code::invalid_utf8, {f, 23, 24}, "this line holds bytes that are not UTF-8 text",
         "invalid byte");
  e.emit(Code::syntax_error, {f, 26, 27}, "the x");
  const std::string text = render_text_all(e.diagnostics(), sm);
  CHECK(valid_utf8(text) == text);
  CHECK(text.find(" --> f.sinew:1:24\n") != std::string::npos);
  CHECK(text.find("1 | A = JOINT 1 0 0 1 % caf\xEF\xBF\xBD\xEF\xBF\xBD x\n"
                  "  |                        ^ invalid byte\n") != std::string::npos);
  // Each invalid byte is one column, as shown: `x` is column 27.
  CHECK(text.find(" --> f.sinew:1:27\n") != std::string::npos);
  CHECK(text.find("  |                           ^\n") != std::string::npos);
  CHECK(count_code_points("caf\xE9\x80 x") == 7);
  CHECK(count_code_points("caf\xC3\xA9") == 4);
}

TEST_CASE("a message or file name that is not UTF-8 renders as UTF-8 text") {
  SourceManager sm;
  FileId f = sm.add("m\xFF.sinew", "J = JOINT 0 0 0 1\n");
  DiagnosticEngine e(sm);
  e.emit(Code::lint_orphan_node, {f, 0, 1}, "node `J` in m\xFF.sinew", "here");
  const std::string text = render_text_all(e.diagnostics(), sm);
  CHECK(valid_utf8(text) == text);
  CHECK(text.find("m\xEF\xBF\xBD.sinew:1:1") != std::string::npos);
}
