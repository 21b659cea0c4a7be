// A whole LSP session as the bytes a client sends, for the in-process tests and the fuzzer's
// seed.
#pragma once
#include <string>
#include <vector>

namespace sinew::lsp::test {

inline std::string frame(const std::string& body) {
  return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

inline std::string transcript() {
  const std::string uri = R"("file:///nonexistent/lsp/t.sinew")";
  const std::string doc = R"({"textDocument": {"uri": )" + uri + "}}";
  const std::string at =
      doc.substr(0, doc.size() - 1) + R"(, "position": {"line": 2, "character": 13}})";
  std::vector<std::string> bodies = {
      R"({"jsonrpc": "2.0", "id": 1, "method": "initialize", "params": {"capabilities": {}}})",
      R"({"jsonrpc": "2.0", "method": "initialized", "params": {}})",
      R"({"jsonrpc": "2.0", "method": "textDocument/didOpen", "params": {"textDocument": {"uri": )" +
          uri +
          R"(, "version": 1, "text": "A = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1\nT = TENDON A B 10 1e9 0.5 % caf\u00e9\nlet x = nope\ncase I { load B (0, -1, 0) N }\n"}}})",
      R"({"jsonrpc": "2.0", "id": 2, "method": "textDocument/hover", "params": )" + at + "}",
      R"({"jsonrpc": "2.0", "id": 3, "method": "textDocument/definition", "params": )" + at + "}",
      R"({"jsonrpc": "2.0", "id": 4, "method": "textDocument/references", "params": )" + at + "}",
      R"({"jsonrpc": "2.0", "id": 5, "method": "textDocument/completion", "params": )" + at + "}",
      R"({"jsonrpc": "2.0", "id": 6, "method": "textDocument/documentSymbol", "params": )" + doc +
          "}",
      R"({"jsonrpc": "2.0", "id": 7, "method": "textDocument/rename", "params": )" +
          at.substr(0, at.size() - 1) + R"(, "newName": "Bee"}})",
      R"({"jsonrpc": "2.0", "method": "textDocument/didChange", "params": {"textDocument": {"uri": )" +
          uri +
          R"(, "version": 2}, "contentChanges": [{"range": {"start": {"line": 3, "character": 8}, "end": {"line": 3, "character": 12}}, "text": "1"}]}})",
      R"({"jsonrpc": "2.0", "method": "textDocument/didClose", "params": )" + doc + "}",
      R"({"jsonrpc": "2.0", "id": 8, "method": "shutdown"})",
      R"({"jsonrpc": "2.0", "method": "exit"})",
  };
  std::string out;
  for (const auto& b : bodies) out += frame(b);
  return out;
}

}  // namespace sinew::lsp::test
