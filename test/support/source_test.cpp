#include <catch2/catch.hpp>

#include "support/source.hpp"

using namespace sinew::support;

TEST_CASE("line and column are 1-based and count code points") {
  SourceFile f("m.sinew", "ab\nc\xc3\xa9x\n\nlast");
  CHECK(f.line_count() == 4);
  CHECK(f.line_col(0).line == 1);
  CHECK(f.line_col(3).line == 2);
  CHECK(f.line_col(3).column == 1);
  // 'x' is after the two-byte 'é': byte 6, code point column 3.
  CHECK(f.line_col(6).column == 3);
  CHECK(f.line_text(2) == "c\xc3\xa9x");
  CHECK(f.line_text(3).empty());
  CHECK(f.line_text(4) == "last");
  CHECK(f.line_text(9).empty());
}

TEST_CASE("loading reports missing files and directories") {
  SourceManager sm;
  LoadError e;
  CHECK_FALSE(sm.load("/nonexistent/file.sinew", &e).valid());
  CHECK(e == LoadError::not_found);
  CHECK_FALSE(sm.load("/tmp", &e).valid());
  CHECK(e == LoadError::is_directory);
}

TEST_CASE("a path is loaded once") {
  SourceManager sm;
  FileId a = sm.add("x.sinew", "J1 = JOINT 0 0 0 1");
  LoadError e;
  FileId b = sm.load("x.sinew", &e);
  CHECK(a == b);
  CHECK(sm.size() == 1);
}
