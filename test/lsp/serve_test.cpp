// lsp::serve in process: a whole session's answers, then thousands of mutated sessions (bytes
// flipped, cut, repeated, framing broken) that must end without an exception or a crash.
#include <catch2/catch.hpp>
#include <random>
#include <sstream>

#include "lsp/server.hpp"
#include "test/lsp/transcript.hpp"

using sinew::lsp::Json;

namespace {

std::vector<Json> messages(const std::string& out) {
  std::vector<Json> all;
  size_t at = 0;
  while ((at = out.find("Content-Length: ", at)) != std::string::npos) {
    size_t length = std::stoul(out.substr(at + 16));
    size_t body = out.find("\r\n\r\n", at) + 4;
    all.push_back(Json::parse(out.substr(body, length)));
    at = body + length;
  }
  return all;
}

const Json* response(const std::vector<Json>& all, int id) {
  for (const auto& m : all)
    if (m.contains("id") && m["id"] == id) return &m;
  return nullptr;
}

}  // namespace

TEST_CASE("a whole session in process: every request answered, exit 0") {
  std::istringstream in(sinew::lsp::test::transcript());
  std::ostringstream out;
  CHECK(sinew::lsp::serve(in, out) == 0);
  auto all = messages(out.str());
  for (int id = 1; id <= 8; ++id) {
    INFO("id " << id);
    const Json* r = response(all, id);
    REQUIRE(r);
    CHECK(r->contains("result"));
  }
  CHECK((*response(all, 2))["result"]["contents"]["value"].get<std::string>().find("node") !=
        std::string::npos);
  CHECK((*response(all, 7))["result"]["changes"].begin()->size() == 3);  // B: def + 2 uses
  bool e0302 = false;
  for (const auto& m : all)
    if (m.value("method", "") == "textDocument/publishDiagnostics")
      for (const auto& d : m["params"]["diagnostics"]) e0302 = e0302 || d["code"] == "E0302";
  CHECK(e0302);
}

TEST_CASE("mutated sessions end cleanly") {
  const std::string seed = sinew::lsp::test::transcript();
  std::mt19937 rng(20261217);
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  for (int round = 0; round < 1500; ++round) {
    std::string s = seed;
    const int edits = 1 + static_cast<int>(pick(8));
    for (int e = 0; e < edits && !s.empty(); ++e) {
      const size_t at = pick(s.size());
      switch (pick(5)) {
        case 0:
          s[at] = static_cast<char>(pick(256));
          break;
        case 1:
          s.erase(at, pick(40));
          break;
        case 2:
          s.insert(at, s.substr(pick(s.size()), pick(60)));
          break;
        case 3:
          s.insert(at, "Content-Length: " + std::to_string(pick(1u << 30)) + "\r\n\r\n");
          break;
        default:
          s.resize(at);
          break;
      }
    }
    std::istringstream in(s);
    std::ostringstream out;
    int rc = -1;
    REQUIRE_NOTHROW(rc = sinew::lsp::serve(in, out));
    CHECK((rc == 0 || rc == 1));
  }
}

TEST_CASE(
    "read ahead: a change followed by a change is not checked; a cancelled request is "
    "not computed") {
  using sinew::lsp::test::frame;
  const std::string uri = R"("file:///nonexistent/lsp/ahead.sinew")";
  auto change = [&](int version, const std::string& text) {
    return frame(R"({"jsonrpc": "2.0", "method": "textDocument/didChange", "params": {)"
                 R"("textDocument": {"uri": )" +
                 uri + R"(, "version": )" + std::to_string(version) +
                 R"(}, "contentChanges": [{"text": ")" + text + R"("}]}})");
  };
  auto hover = [&](int id) {
    return frame(R"({"jsonrpc": "2.0", "id": )" + std::to_string(id) +
                 R"(, "method": "textDocument/hover", "params": {"textDocument": {"uri": )" + uri +
                 R"(}, "position": {"line": 0, "character": 0}}})");
  };
  const std::string session =
      frame(
          R"({"jsonrpc": "2.0", "id": 1, "method": "initialize", "params": {"capabilities": {}}})") +
      frame(R"({"jsonrpc": "2.0", "method": "textDocument/didOpen", "params": {"textDocument": {)"
            R"("uri": )" +
            uri + R"(, "version": 1, "text": "A = JOINT 0 0 0 1 /GROUNDED\n"}}})") +
      change(2, "A = JOINT 0 0 0 1 /GROUNDED\\nB = JOINT 1 0 0 nope\\n") +  // never checked
      change(3, "A = JOINT 0 0 0 1 /GROUNDED\\n") +                         // checked
      hover(4) + frame(R"({"jsonrpc": "2.0", "method": "$/cancelRequest", "params": {"id": 4}})") +
      hover(5) + change(6, "A = JOINT 0 0 0 1 /GROUNDED\\nC = JOINT 1 0 0 nope\\n") + hover(7) +
      frame(R"({"jsonrpc": "2.0", "id": 8, "method": "shutdown"})") +
      frame(R"({"jsonrpc": "2.0", "method": "exit"})");
  std::istringstream in(session);
  std::ostringstream out;
  CHECK(sinew::lsp::serve(in, out) == 0);
  const auto all = messages(out.str());
  std::vector<int64_t> published;
  for (const auto& m : all)
    if (m.value("method", "") == "textDocument/publishDiagnostics")
      published.push_back(m["params"].value("version", int64_t{-1}));
  CHECK(published == std::vector<int64_t>{1, 3, 6});
  REQUIRE(response(all, 4));
  CHECK((*response(all, 4))["error"]["code"] == -32800);
  REQUIRE(response(all, 5));
  CHECK((*response(all, 5))["result"]["contents"]["value"].get<std::string>().find("node") !=
        std::string::npos);
  REQUIRE(response(all, 7));  // a change with a request after it is checked before it
  CHECK(response(all, 7)->contains("result"));
}
