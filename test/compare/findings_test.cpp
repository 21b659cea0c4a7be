// The findings language on small made-up tables: no study, no solving. Units: N, %.
#include <catch2/catch.hpp>
#include <string>

#include "apps/sinew/compare_findings.hpp"

using namespace sinew::cli::compare;

namespace {

// A file holding one finding whose `holds` is `expr`.
std::string file_with(const std::string& expr, const std::string& extra = "") {
  return R"({"sinew_findings_version": 1, "findings": [{"id": "f", "text": "t", "holds": ")" +
         expr + "\"" + extra + "}]}";
}

std::optional<Finding> one(const std::string& expr, FindingsError& e) {
  auto fs = parse_findings(file_with(expr), e);
  if (!fs) return std::nullopt;
  REQUIRE(fs->size() == 1);
  return (*fs)[0];
}

// Two cases; model 1 / model 2 tensions and the published pair.
Table table() {
  std::vector<ReferenceRow> ref = {{"I", "", "AC/BC", 5.0, 20.0, 300.0, 2},
                                   {"I", "", "CD", 30.0, 15.0, -50.0, 3},
                                   {"II", "", "CD", 0.0, 12.0, std::nullopt, 4}};
  auto m1 = [](const std::string& c, const std::string& n) -> std::optional<double> {
    if (c == "I") return n == "AC" ? 6.0 : 28.0;
    return 0.01;  // II: CD slack in model 1
  };
  auto m2 = [](const std::string& c, const std::string& n) -> std::optional<double> {
    if (c == "I") return n == "BC" ? 18.0 : 14.0;
    return std::nullopt;  // II: model 2 did not solve
  };
  return build(ref, m1, m2);
}

std::optional<bool> holds(const std::string& expr, Values v = Values::simulated) {
  FindingsError e;
  auto f = one(expr, e);
  INFO(expr << ": " << e.message);
  REQUIRE(f);
  return evaluate(*f, table(), v).holds;
}

}  // namespace

TEST_CASE("arithmetic, comparisons and logic on a table") {
  CHECK(holds("T2(I, AC/BC) >= 3 * T1(I, AC/BC)") == true);  // 18 >= 18
  CHECK(holds("T2(I, AC/BC) > 3 * T1(I, AC/BC)") == false);
  CHECK(holds("T1(I, CD) - T2(I, CD) == 14") == true);
  CHECK(holds("(1 + 2) * 3 == 9 && !(2 > 3) || 0") == true);
  CHECK(holds("1 + 2 * 3 == 7") == true);  // * binds tighter than +
  CHECK(holds("-2 * -3 == 6 && 6 / 4 == 1.5 && 1e2 == 100") == true);
  CHECK(holds("abs(pct(I, CD)) == 50 && min(1, 2, -3) == -3 && max(1, 7, 2) == 7") == true);
  CHECK(holds("pct(I, AC/BC) == 200") == true);  // (18 - 6) / 6
}

TEST_CASE("published values: the same expression on the reference's own columns") {
  CHECK(holds("T2(I, AC/BC) == 4 * T1(I, AC/BC)", Values::published) == true);  // 20 = 4 x 5
  CHECK(holds("pct(I, AC/BC) == 300", Values::published) == true);
  CHECK(holds("mae1(I) == 0", Values::published) == true);
  CHECK(holds("mae1(I) == 1.5") == true);  // |6 - 5| and |28 - 30|
}

TEST_CASE("unknown values propagate, except where logic decides without them") {
  CHECK_FALSE(holds("T2(II, CD) > 1").has_value());  // model 2 did not solve case II
  CHECK_FALSE(holds("pct(II, CD) > 0").has_value());
  CHECK(holds("T2(II, CD) > 1 && 1 > 2") == false);  // known false either way
  CHECK(holds("T2(II, CD) > 1 || 2 > 1") == true);
  CHECK_FALSE(holds("T1(I, CD) / 0 > 1").has_value());       // no infinity printed as a value
  CHECK_FALSE(holds("slack_count(0.05) == 1").has_value());  // a missing tension
  CHECK(holds("slack_count(0.05) == 1", Values::published) == true);  // the 0 N of case II
  CHECK(holds("slack_count(0.05) == 1 && T1(II, CD) < 0.05", Values::published) == true);
}

TEST_CASE("mistakes in a findings file are errors at their place") {
  FindingsError e;
  std::string bad = "T1(I, CD) >> 2";
  std::string text = file_with(bad);
  CHECK_FALSE(parse_findings(text, e));
  CHECK(e.message.find("unexpected") != std::string::npos);
  CHECK(text.substr(e.offset, 1) == ">");  // the second `>` of `>>`
  CHECK(e.offset == text.find(bad) + 11);

  for (const char* expr :
       {"T1(I)", "T1(I, CD", "foo(1)", "1 <", "1 < 2 < 3", "abs(1, 2)", "T1(, CD)", "1e999 > 0",
        "(((((((((((((((((((((((((((((((((((((((((("
        "(((((((((((((((((((((((((((1)))))))))))))))))))))))))))))))))))))))))"
        ")))))))))))))))))))))))))))"}) {
    INFO(expr);
    FindingsError err;
    CHECK_FALSE(parse_findings(file_with(expr), err));
    CHECK_FALSE(err.message.empty());
    CHECK(err.length == 1);  // located in the file
  }
  for (const char* text2 :
       {"", "[]", "{\"findings\": []}", "{\"sinew_findings_version\": 2, \"findings\": []}",
        R"({"sinew_findings_version": 1, "findings": [{"id": "a", "text": "t"}]})",
        R"({"sinew_findings_version": 1, "findings": [{"id": "a", "text": "t", "holds": "1",
            "hold": "2"}]})",
        R"({"sinew_findings_version": 1, "findings": [{"id": "a", "text": "t", "holds": "1"},
            {"id": "a", "text": "t", "holds": "1"}]})",
        R"({"sinew_findings_version": 1, "findings": [{"id": "a,b", "text": "t", "holds": "1"}]})",
        R"({"sinew_findings_version": 1, "findings": [{"id": "a", "text": "t", "holds": "1",
            "measured": "yes"}]})"}) {
    INFO(text2);
    FindingsError err;
    CHECK_FALSE(parse_findings(text2, err));
    CHECK_FALSE(err.message.empty());
  }
}

TEST_CASE("names a reference table lacks are errors at the name") {
  std::vector<ReferenceRow> ref = {{"I", "", "CD", 30.0, 15.0, -50.0, 3}};
  for (const char* expr : {"T1(I, EH) > 0", "effect(IV) > 0", "1 > 0 && pct(II, CD) > 0"}) {
    INFO(expr);
    std::string text = file_with(expr);
    FindingsError e;
    auto fs = parse_findings(text, e);
    REQUIRE(fs);
    auto err = check_names(*fs, ref, text);
    REQUIRE(err);
    CHECK(err->message.find("reference table has no") != std::string::npos);
    std::string name = text.substr(err->offset, err->length);
    CHECK((name == "T1" || name == "effect" || name == "pct"));
  }
  std::string ok = file_with("T1(I, CD) > 0 && effect(I) >= 0");
  FindingsError e;
  auto fs = parse_findings(ok, e);
  REQUIRE(fs);
  CHECK_FALSE(check_names(*fs, ref, ok).has_value());
}

TEST_CASE("a finding's value and recorded status") {
  FindingsError e;
  auto fs = parse_findings(file_with("T2(I, CD) < T1(I, CD)",
                                     R"x(, "value": "T2(I, CD) / T1(I, CD)", "measured": true)x"),
                           e);
  INFO(e.message);
  REQUIRE(fs);
  FindingResult r = evaluate((*fs)[0], table(), Values::simulated);
  CHECK(r.holds == true);
  CHECK(*r.value == Approx(0.5));
  CHECK((*fs)[0].measured == true);
  Table t = table();
  add_findings(t, *fs);
  REQUIRE(t.findings.size() == 1);
  CHECK(t.findings[0].paper_holds == true);  // 15 < 30
  CHECK(*t.findings[0].paper_value == Approx(0.5));
  CHECK(render_table(t).find("holds") != std::string::npos);
  CHECK(render_json(t).find("\"findings\"") != std::string::npos);
}
