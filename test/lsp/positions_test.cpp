// lsp/positions: byte offsets <-> UTF-16 (line, character); file URIs.
#include "lsp/positions.hpp"

#include <catch2/catch.hpp>

using namespace sinew::lsp;

TEST_CASE("positions count UTF-16 code units") {
  // é: 2 bytes, 1 unit; ☃: 3 bytes, 1 unit; 𝄞: 4 bytes, 2 units (a surrogate pair).
  const std::string text = "first\nx \xC3\xA9\xE2\x98\x83\xF0\x9D\x84\x9E err\n";
  sinew::support::SourceFile f("t", text);
  const auto err = static_cast<uint32_t>(text.find("err"));
  Position p = position_of(f, err);
  CHECK(p.line == 1);
  CHECK(p.character == 7);  // "x " 2, é 1, ☃ 1, 𝄞 2, " " 1
  CHECK(offset_of(text, p) == err);
  CHECK(utf16_length("\xF0\x9D\x84\x9E") == 2);
  // Inside the surrogate pair: the character's start. Past the line's end: the line's end.
  CHECK(offset_of(text, {1, 5}) == text.find("\xF0"));
  CHECK(offset_of(text, {1, 500}) == text.find("err") + 3);
  CHECK(offset_of(text, {9, 0}) == text.size());
  CHECK(position_of(f, 100000).line == 2);
}

TEST_CASE("file URIs and paths") {
  CHECK(path_of_uri("file:///a%20b/c%C3%A9.sinew") == "/a b/c\xC3\xA9.sinew");
  CHECK(path_of_uri("file://localhost/x") == "/x");
  CHECK(path_of_uri("untitled:Untitled-1").empty());
  CHECK(path_of_uri("file://host/x").empty());
  CHECK(uri_of_path("/a b/c\xC3\xA9.sinew") == "file:///a%20b/c%C3%A9.sinew");
  CHECK(path_of_uri(uri_of_path("/x/%y#z?")) == "/x/%y#z?");
}
