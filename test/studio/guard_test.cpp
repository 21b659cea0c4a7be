// The studio's request guard: Host, Origin and token, as the server applies them.
#include "studio/guard.hpp"

#include <catch2/catch.hpp>

using sinew::studio::Guard;
using sinew::studio::RequestFacts;
using sinew::studio::Verdict;

namespace {
const std::string kToken = "0123456789abcdef0123456789abcdef";
}

TEST_CASE("guard: the token in the cookie, the header or the query", "[studio]") {
  Guard g(8470, kToken);
  CHECK(g.judge({"127.0.0.1:8470", "", "", "a=b; sinew_studio_8470=" + kToken, ""}) == Verdict::ok);
  CHECK(g.judge({"localhost:8470", "", "", "", kToken}) == Verdict::ok);
  CHECK(g.judge({"127.0.0.1:8470", "", kToken, "", ""}) == Verdict::ok_by_query);
  CHECK(g.judge({"127.0.0.1:8470", "", "", "", ""}) == Verdict::no_token);
  CHECK(g.judge({"127.0.0.1:8470", "", "nope", "sinew_studio_9999=" + kToken, ""}) ==
        Verdict::no_token);
  CHECK(g.set_cookie().starts_with("sinew_studio_8470=" + kToken + ";"));
}

TEST_CASE("guard: foreign Host and Origin are refused first", "[studio]") {
  Guard g(8470, kToken);
  CHECK(g.judge({"evil.example:8470", "", "", "", kToken}) == Verdict::bad_host);
  CHECK(g.judge({"127.0.0.1:8471", "", "", "", kToken}) == Verdict::bad_host);
  CHECK(g.judge({"", "", "", "", kToken}) == Verdict::bad_host);
  CHECK(g.judge({"127.0.0.1:8470", "http://evil.example", "", "", kToken}) == Verdict::bad_origin);
  CHECK(g.judge({"127.0.0.1:8470", "http://127.0.0.1:8470", "", "", kToken}) == Verdict::ok);
  CHECK(g.judge({"127.0.0.1:8470", "null", "", "", kToken}) == Verdict::bad_origin);
}

TEST_CASE("guard: random tokens are 32 hex digits and differ", "[studio]") {
  const std::string a = sinew::studio::random_token();
  CHECK(a.size() == 32);
  CHECK(a.find_first_not_of("0123456789abcdef") == std::string::npos);
  CHECK(a != sinew::studio::random_token());
}
