// Range formatting's edits: only the lines asked for, line endings kept, blank runs collapsed as
// the whole layout collapses them, and nothing when the texts do not pair.
#include "lsp/format_range.hpp"

#include <catch2/catch.hpp>

#include "grammar/format.hpp"

using sinew::lsp::range_edits;
using sinew::lsp::TextEdit;

namespace {

std::string apply(std::string text, std::vector<TextEdit> edits) {
  std::sort(edits.begin(), edits.end(), [](auto& a, auto& b) { return a.begin > b.begin; });
  for (const TextEdit& e : edits) text.replace(e.begin, e.end - e.begin, e.text);
  return text;
}

std::string format_lines(const std::string& text, uint32_t first, uint32_t last) {
  auto edits = range_edits(text, sinew::grammar::format_source(text), first, last);
  REQUIRE(edits);
  return apply(text, *edits);
}

}  // namespace

TEST_CASE("range formatting touches only the lines of the range") {
  const std::string text = "A  =  JOINT 0 0 0 1 /GROUNDED\nB  =  JOINT 1 0 0 1\n";
  CHECK(format_lines(text, 0, 0) == "A = JOINT 0 0 0 1 /GROUNDED\nB  =  JOINT 1 0 0 1\n");
  CHECK(format_lines(text, 1, 1) == "A  =  JOINT 0 0 0 1 /GROUNDED\nB = JOINT 1 0 0 1\n");
  CHECK(format_lines(text, 0, 5) == sinew::grammar::format_source(text));
}

TEST_CASE("CRLF endings stay; blank runs collapse as the whole layout does") {
  CHECK(format_lines("A  = JOINT 0 0 0 1 /GROUNDED\r\nB = JOINT 1 0 0 1\r\n", 0, 0) ==
        "A = JOINT 0 0 0 1 /GROUNDED\r\nB = JOINT 1 0 0 1\r\n");
  const std::string runs = "\n \nA = JOINT 0 0 0 1 /GROUNDED\n\n  \n\nB = JOINT 1 0 0 1\n\n\n";
  CHECK(format_lines(runs, 0, 9) == sinew::grammar::format_source(runs));
  // the middle run only: one empty line stays; the leading and trailing runs are untouched
  CHECK(format_lines(runs, 3, 5) == "\n \nA = JOINT 0 0 0 1 /GROUNDED\n\nB = JOINT 1 0 0 1\n\n\n");
  // a run only partly inside the range is left as it is
  CHECK(format_lines(runs, 4, 9) ==
        "\n \nA = JOINT 0 0 0 1 /GROUNDED\n\n  \n\nB = JOINT 1 0 0 1\n");
}

TEST_CASE("texts that are not one layout of the other give no edits") {
  CHECK_FALSE(range_edits("A = JOINT 0 0 0 1\n", "A = JOINT 0 0 0 1\nB = JOINT 1 0 0 1\n", 0, 1));
  CHECK_FALSE(range_edits("A = JOINT 0 0 0 1\nB = JOINT 1 0 0 1\n", "A = JOINT 0 0 0 1\n", 0, 1));
  auto none = range_edits("A = JOINT 0 0 0 1\n", "A = JOINT 0 0 0 1\n", 0, 0);
  REQUIRE(none);
  CHECK(none->empty());
}
