#include "support/json_depth.hpp"

#include <catch2/catch.hpp>
#include <string>

using sinew::support::json_too_deep;

TEST_CASE("json nesting is counted outside strings only") {
  CHECK_FALSE(json_too_deep("{}", 1));
  CHECK(json_too_deep("[[]]", 1));
  CHECK_FALSE(json_too_deep("[[]]", 2));
  CHECK_FALSE(
      json_too_deep(R"({"a":"[[[[\"[[[["})", 1));     // brackets and an escaped quote in a string
  CHECK(json_too_deep(R"({"a":"\\","b":[[]]})", 2));  // an escaped backslash ends the string
  CHECK_FALSE(json_too_deep("[][][][]", 1));          // siblings do not nest
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  CHECK(json_too_deep(deep));
  CHECK_FALSE(json_too_deep(std::string(256, '[') + std::string(256, ']')));
  CHECK(json_too_deep(std::string(257, '{')));  // unterminated: still too deep
}
