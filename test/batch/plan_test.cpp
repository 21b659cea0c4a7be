// The run order of a plan, the key of each run, sampling by seed and the plan's JSON form.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "batch/batch_plan.hpp"

using namespace sinew::cli::batch;

namespace {

Plan two_files() {
  Plan p;
  p.files = {{"a.sinew", {{"topology", {"rhombus", "v"}}}, {}}, {"b.sinew", {}, {}}};
  ParamAxis L{"L", "mm", {10, 15, 20}, Dist::none, 0, 0};
  ParamAxis n{"n", "", {1, 2}, Dist::none, 0, 0};
  p.params = {L, n};
  return p;
}

}  // namespace

TEST_CASE("runs are numbered file, variants, then params with the last axis fastest", "[batch]") {
  Plan p = two_files();
  REQUIRE(p.param_points() == 6);
  REQUIRE(p.runs_of(0) == 12);
  REQUIRE(p.runs_of(1) == 6);
  REQUIRE(p.total() == 18);
  RunKey k0 = run_key(p, 0);
  CHECK(k0.file == 0);
  CHECK(k0.variants[0].second == "rhombus");
  CHECK(k0.params == std::vector<double>{10, 1});
  RunKey k1 = run_key(p, 1);
  CHECK(k1.params == std::vector<double>{10, 2});
  RunKey k6 = run_key(p, 6);
  CHECK(k6.variants[0].second == "v");
  CHECK(k6.params == std::vector<double>{10, 1});
  RunKey k17 = run_key(p, 17);
  CHECK(k17.file == 1);
  CHECK(k17.variants.empty());
  CHECK(k17.params == std::vector<double>{20, 2});
  CHECK(describe(p, k17) == "run 17 (file=b.sinew, L_mm=20, n=2)");
}

TEST_CASE("every run has a distinct key", "[batch]") {
  Plan p = two_files();
  std::set<std::string> keys;
  for (size_t r = 0; r < p.total(); ++r) {
    std::string d = describe(p, run_key(p, r));
    keys.insert(d.substr(d.find('(')));
  }
  CHECK(keys.size() == p.total());
}

TEST_CASE("the variant columns are the union of the files' variants", "[batch]") {
  Plan p = two_files();
  p.files[1].variants = {{"mode", {"x"}}, {"topology", {"v"}}};
  CHECK(p.variant_columns() == std::vector<std::string>{"topology", "mode"});
}

TEST_CASE("sampled values depend on the seed, the axis and the sample number only", "[batch]") {
  Plan p;
  p.files = {{"a.sinew", {}, {}}};
  p.params = {{"x", "", {}, Dist::uniform, 1, 2}, {"E", "MPa", {}, Dist::normal, 1000, 50}};
  p.samples = 2000;
  p.seed = 7;
  REQUIRE(p.total() == 2000);
  double sum_x = 0, sum_e = 0, sum_e2 = 0;
  for (size_t s = 0; s < p.samples; ++s) {
    double x = sample_value(p, 0, s), e = sample_value(p, 1, s);
    REQUIRE(x >= 1);
    REQUIRE(x < 2);
    sum_x += x;
    sum_e += e;
    sum_e2 += (e - 1000) * (e - 1000);
  }
  double n = static_cast<double>(p.samples);
  CHECK(sum_x / n == Approx(1.5).margin(0.03));
  CHECK(sum_e / n == Approx(1000).margin(5));
  CHECK(std::sqrt(sum_e2 / n) == Approx(50).margin(4));
  // Same seed, same values; the run key carries them.
  CHECK(run_key(p, 5).params[0] == sample_value(p, 0, 5));
  Plan q = p;
  CHECK(sample_value(q, 0, 5) == sample_value(p, 0, 5));
  q.seed = 8;
  CHECK(sample_value(q, 0, 5) != sample_value(p, 0, 5));
  CHECK(sample_value(p, 0, 5) != sample_value(p, 0, 6));
}

TEST_CASE("a grid axis times samples: samples are the fastest index", "[batch]") {
  Plan p;
  p.files = {{"a.sinew", {}, {}}};
  p.params = {{"L", "mm", {1, 2}, Dist::none, 0, 0}, {"x", "", {}, Dist::uniform, 0, 1}};
  p.samples = 3;
  REQUIRE(p.total() == 6);
  CHECK(run_key(p, 0).params[0] == 1);
  CHECK(run_key(p, 2).params[0] == 1);
  CHECK(run_key(p, 3).params[0] == 2);
  CHECK(run_key(p, 4).params[1] == run_key(p, 1).params[1]);  // same sample, other L
}

TEST_CASE("the plan's JSON round-trips and its hash changes with the plan", "[batch]") {
  Plan p = two_files();
  p.params.push_back({"x", "N", {}, Dist::normal, 3.25, 0.1});
  p.samples = 4;
  p.seed = 123456789012345ULL;
  p.cases = {"I"};
  p.sets = {"k=2"};
  auto back = plan_from_json(plan_json(p));
  REQUIRE(back);
  CHECK(plan_json(*back) == plan_json(p));
  CHECK(plan_hash(*back) == plan_hash(p));
  CHECK(plan_hash(p).size() == 16);
  Plan q = p;
  q.params[0].values[1] = 16;
  CHECK(plan_hash(q) != plan_hash(p));
  // The same paths with other contents: another plan, and the message names the file.
  p.files[1].digest = "0123456789abcdef";
  Plan edited = p;
  edited.files[1].digest = "fedcba9876543210";
  CHECK(plan_from_json(plan_json(p))->files[1].digest == "0123456789abcdef");
  CHECK(plan_hash(edited) != plan_hash(p));
  CHECK(plan_difference(p, edited).find("`b.sinew` (or a file it imports) was edited") == 0);
  CHECK_FALSE(plan_from_json("{\"files\": 3}"));
  CHECK_FALSE(plan_from_json("not json"));
}

TEST_CASE("--table is in the plan only when given, so default plans hash as before", "[batch]") {
  Plan p = two_files();
  CHECK(plan_json(p).find("\"table\"") == std::string::npos);
  Plan t = p;
  t.table = "nodes";
  auto back = plan_from_json(plan_json(t));
  REQUIRE(back);
  CHECK(back->table == "nodes");
  CHECK(plan_from_json(plan_json(p))->table.empty());
  CHECK(plan_hash(t) != plan_hash(p));
}

TEST_CASE("override texts carry the unit", "[batch]") {
  CHECK(override_text(12.5, "mm") == "12.5 mm");
  CHECK(override_text(3, "") == "3");
  CHECK(override_text(-1, "N") == "-1 N");
}
