// lsp/transport: Content-Length framing, limits, recovery after a bad header, early ends.
#include "lsp/transport.hpp"

#include <catch2/catch.hpp>
#include <sstream>

using sinew::lsp::Incoming;
using sinew::lsp::Reader;

TEST_CASE("framed messages are read one by one, headers in any case") {
  std::istringstream in(
      "Content-Length: 2\r\n\r\n{}content-length:3\r\nContent-Type: x\r\n\r\n[1]");
  Reader r(in);
  Incoming a = r.next();
  REQUIRE(a.kind == Incoming::message);
  CHECK(a.body == "{}");
  Incoming b = r.next();
  REQUIRE(b.kind == Incoming::message);
  CHECK(b.body == "[1]");
  CHECK(r.next().kind == Incoming::eof);
}

TEST_CASE("a message over the limit is refused, skipped, and the next one read") {
  std::istringstream in("Content-Length: 20\r\n\r\n01234567890123456789Content-Length: 1\r\n\r\nx");
  Reader r(in, 10);
  Incoming a = r.next();
  CHECK(a.kind == Incoming::too_large);
  CHECK(a.length == 20);
  Incoming b = r.next();
  REQUIRE(b.kind == Incoming::message);
  CHECK(b.body == "x");
}

TEST_CASE("a huge or overflowing Content-Length allocates nothing and ends at the input's end") {
  std::istringstream in("Content-Length: 104857600\r\n\r\n{\"a\"");
  Reader r(in);
  CHECK(r.next().kind == Incoming::too_large);
  CHECK(r.next().kind == Incoming::eof);
  std::istringstream over("Content-Length: 999999999999999999999999999\r\n\r\n");
  Reader r2(over);
  CHECK(r2.next().kind == Incoming::too_large);
  CHECK(r2.next().kind == Incoming::eof);
}

TEST_CASE("bad headers are reported and reading goes on") {
  std::istringstream in(
      "Content-Type: a\r\n\r\nContent-Length: -1\r\n\r\nContent-Length: 1\r\n\r\nz");
  Reader r(in);
  CHECK(r.next().kind == Incoming::bad_header);
  CHECK(r.next().kind == Incoming::bad_header);
  CHECK(r.next().body == "z");
  std::istringstream longline(std::string(10000, 'x') + "\r\n\r\nContent-Length: 1\r\n\r\nq");
  Reader r2(longline);
  CHECK(r2.next().kind == Incoming::bad_header);
  Incoming q = r2.next();  // the rest of the long line was dropped; the next message reads
  REQUIRE(q.kind == Incoming::message);
  CHECK(q.body == "q");
}

TEST_CASE("the input ending inside a header or a body is the end") {
  for (const char* text :
       {"Content-Len", "Content-Length: 10\r\n", "Content-Length: 10\r\n\r\nabc"}) {
    std::istringstream in(text);
    Reader r(in);
    CHECK(r.next().kind == Incoming::eof);
  }
}
