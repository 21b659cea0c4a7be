// The comparison table: parsing the published CSV, pairing, % change, MAE, and the study's
// findings (studies/extensor/findings.json) on it.
#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <sstream>

#include "apps/sinew/compare_findings.hpp"
#include "apps/sinew/compare_run.hpp"
#include "apps/sinew/compare_table.hpp"

using namespace sinew::cli::compare;

namespace {
std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
std::vector<ReferenceRow> paper() {
  ReferenceError e;
  auto rows = parse_reference(read(SINEW_SOURCE_DIR "/studies/extensor/paper_table.csv"), e);
  REQUIRE(rows);
  return *rows;
}
// A lookup that answers the published value itself (model 1 or 2).
TensionLookup published(const std::vector<ReferenceRow>& ref, bool second) {
  return [ref, second](const std::string& c, const std::string& n) -> std::optional<double> {
    for (const auto& r : ref) {
      auto [n1, n2] = element_names(r.element);
      if (r.case_name == c && (second ? n2 : n1) == n) return second ? r.model2 : r.model1;
    }
    return std::nullopt;
  };
}
}  // namespace

TEST_CASE("the paper's table parses: 20 rows, Case III without GF") {
  auto rows = paper();
  REQUIRE(rows.size() == 20);
  CHECK(rows[0].case_name == "I");
  CHECK(rows[0].element == "AC/BC");
  CHECK(*rows[0].model1 == Approx(5.4));
  CHECK(*rows[0].pct == Approx(305.0));
  CHECK(rows[7].case_name == "II");
  CHECK_FALSE(rows[7].pct.has_value());  // AC = 0: % change undefined
  int case3 = 0;
  for (const auto& r : rows) case3 += r.case_name == "III" ? 1 : 0;
  CHECK(case3 == 6);
}

TEST_CASE("a malformed reference names its line") {
  ReferenceError e;
  CHECK_FALSE(parse_reference("case,inputs,element,model1_N,model2_N\n", e));
  CHECK(e.line == 1);
  CHECK(e.message.find("pct_change") != std::string::npos);
  std::string text =
      "# c\ncase,inputs,element,model1_N,model2_N,pct_change\nI,x,AC,1,2,3\nI,x,CD,abc,2,\n";
  CHECK_FALSE(parse_reference(text, e));
  CHECK(e.line == 4);
  CHECK_FALSE(parse_reference("case,inputs,element,model1_N,model2_N,pct_change\nI,x,AC,1\n", e));
  CHECK(e.line == 2);
  CHECK_FALSE(parse_reference("# only a comment\n", e));
}

TEST_CASE("inputs and element names") {
  auto in = parse_inputs("EC=25 DI=0 PI=12.5");
  REQUIRE(in);
  REQUIRE(in->size() == 3);
  CHECK((*in)[2].first == "PI");
  CHECK((*in)[2].second == Approx(12.5));
  CHECK_FALSE(parse_inputs("EC=abc"));
  CHECK_FALSE(parse_inputs("=25"));
  CHECK(element_names("AC/BC") == std::pair<std::string, std::string>{"AC", "BC"});
  CHECK(element_names("CD") == std::pair<std::string, std::string>{"CD", "CD"});
}

TEST_CASE("the published values compared with themselves: zero error, the paper's % change") {
  auto ref = paper();
  Table t = build(ref, published(ref, false), published(ref, true));
  REQUIRE(t.rows.size() == 20);
  REQUIRE(t.cases.size() == 3);
  for (const auto& c : t.cases) {
    CHECK(*c.mae1 == Approx(0.0));
    CHECK(*c.mae2 == Approx(0.0));
  }
  // Recomputed from rounded tensions: close to the printed column, not equal (EXTENSOR.md §1).
  CHECK(*t.rows[0].pct == Approx(303.7).margin(0.1));
  CHECK_FALSE(t.rows[7].pct.has_value());
  CHECK(*t.cases[0].paper_effect == Approx((305 + 9.4 + 32.8 + 50 + 32.6 + 72.8 + 17.1) / 7));
}

TEST_CASE("the paper's own table satisfies every finding of findings.json") {
  auto ref = paper();
  FindingsError e;
  auto fs = parse_findings(read(SINEW_SOURCE_DIR "/studies/extensor/findings.json"), e);
  INFO(e.message);
  REQUIRE(fs);
  REQUIRE_FALSE(check_names(*fs, ref, "").has_value());
  Table t = build(ref, published(ref, false), published(ref, true));
  for (const Finding& f : *fs) {
    INFO(f.id);
    // Simulated = the published tensions, % changes recomputed from them; and the published
    // columns themselves: the paper's numbers make each finding true either way.
    CHECK(evaluate(f, t, Values::simulated).holds == true);
    CHECK(evaluate(f, t, Values::published).holds == true);
  }
  CHECK(*evaluate((*fs)[0], t, Values::published).value == Approx(21.8 / 5.4));
}

TEST_CASE("findings fail when the numbers say otherwise; missing values stay unknown") {
  auto ref = paper();
  FindingsError e;
  auto fs = parse_findings(read(SINEW_SOURCE_DIR "/studies/extensor/findings.json"), e);
  REQUIRE(fs);
  auto same = [](const std::string&, const std::string&) -> std::optional<double> { return 10.0; };
  Table t = build(ref, same, same);
  std::vector<std::string> held;
  for (const Finding& f : *fs)
    if (evaluate(f, t, Values::simulated).holds != false) held.push_back(f.id);
  // 10 N everywhere: no change, nothing slack; only "BC > 5 N" and "CD + EH < 75 N" hold.
  CHECK(held == std::vector<std::string>{"case2_bc_carries_interossei", "slips_below_inputs"});
  auto none = [](const std::string&, const std::string&) -> std::optional<double> { return {}; };
  Table u = build(ref, none, none);
  for (const Finding& f : *fs) {
    INFO(f.id);
    CHECK_FALSE(evaluate(f, u, Values::simulated).holds.has_value());
  }
}

TEST_CASE("differences, MAE and the renderers") {
  std::vector<ReferenceRow> ref = {{"I", "EC=25", "AC/BC", 5.0, 20.0, 300.0, 2},
                                   {"I", "EC=25", "CD", 30.0, 30.0, 0.0, 3}};
  std::map<std::string, double> m1{{"AC", 6.0}, {"CD", 28.0}}, m2{{"BC", 18.0}, {"CD", 33.0}};
  auto look = [](const std::map<std::string, double>& m) {
    return [m](const std::string&, const std::string& n) -> std::optional<double> {
      auto it = m.find(n);
      return it == m.end() ? std::nullopt : std::optional<double>(it->second);
    };
  };
  Table t = build(ref, look(m1), look(m2));
  CHECK(*t.rows[0].diff1 == Approx(1.0));
  CHECK(*t.rows[1].diff2 == Approx(3.0));
  CHECK(*t.rows[0].pct == Approx(200.0));
  CHECK(*t.cases[0].mae1 == Approx(1.5));
  CHECK(*t.cases[0].mae2 == Approx(2.5));
  CHECK(render_table(t).find("AC/BC") != std::string::npos);
  std::string csv = render_csv(t);
  CHECK(csv.find("I,CD,28.0000,33.0000,17.8571,30.0000,30.0000,0.0000,-2.0000,3.0000") !=
        std::string::npos);
  CHECK(render_json(t).find("\"mae_model2_N\": 2.5") != std::string::npos);
  CHECK_FALSE(percent_change(0.01, 5).has_value());
}
