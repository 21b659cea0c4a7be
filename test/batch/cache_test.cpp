// The batch's run cache (batch/run_cache.hpp) changes how a run compiles, never what it gives:
// plans over the extensor model's variants, params that move its nodes, and every case, a
// sampled plan, and runs that fail (a param value out of range, an unknown case) are executed
// both with one shared cache and the per-run way; every row must be the same, bit for bit.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "batch/batch_run.hpp"

namespace {

using namespace sinew::cli::batch;

const std::string kFinger = std::string(SINEW_SOURCE_DIR) + "/studies/extensor/finger.sinew";
const std::string kRhombus = std::string(SINEW_SOURCE_DIR) + "/examples/batch/rhombus.sinew";

// Every field of two rows, doubles compared exactly.
void require_same(const Row& a, const Row& b) {
  CHECK(a.case_name == b.case_name);
  CHECK(a.element == b.element);
  CHECK(a.kind == b.kind);
  CHECK(a.tension == b.tension);
  CHECK(a.slack == b.slack);
  CHECK(a.converged == b.converged);
  CHECK(a.residual == b.residual);
  CHECK(a.iterations == b.iterations);
  CHECK(a.status == b.status);
  CHECK(a.message == b.message);
  REQUIRE(a.cells.size() == b.cells.size());
  for (size_t i = 0; i < a.cells.size(); ++i) CHECK(a.cells[i] == b.cells[i]);
}

// How many cases run `out` solved (its rows' distinct cases, failures to compile or an unknown
// case left out): each is one request for newton's set-up.
size_t solves_of(const RunOutcome& out) {
  size_t n = 0;
  std::string last = "\x01";
  for (const Row& r : out.rows) {
    if (r.status == "compile_error" || r.status == "no_such_case" || r.case_name == last) continue;
    last = r.case_name;
    ++n;
  }
  return n;
}

struct Compared {
  size_t rows = 0, solves = 0, built = 0, reused = 0;
};

// Runs every run of `plan` cached and uncached; returns how many rows were compared and how
// the cache's set-ups were used. `kept`: how many files the cache must hold parsed afterwards
// (else the test proves nothing).
Compared compare_runs(const Plan& plan, size_t kept = 1) {
  RunCache cache;
  Compared out;
  size_t& rows = out.rows;
  for (size_t run = 0; run < plan.total(); ++run) {
    const RunKey key = run_key(plan, run);
    const RunOutcome fresh = execute_run(plan, key);
    const RunOutcome cached = execute_run(plan, key, &cache);
    INFO(describe(plan, key));
    CHECK(fresh.failed == cached.failed);
    CHECK(fresh.summary == cached.summary);
    REQUIRE(fresh.rows.size() == cached.rows.size());
    for (size_t i = 0; i < fresh.rows.size(); ++i) require_same(fresh.rows[i], cached.rows[i]);
    CHECK(render_run(plan, key, fresh.rows, Format::csv) ==
          render_run(plan, key, cached.rows, Format::csv));
    rows += fresh.rows.size();
    out.solves += solves_of(cached);
  }
  CHECK(cache.kept() == kept);
  out.built = cache.setups()->built();
  out.reused = cache.setups()->reused();
  // newton asks for one set-up per case solve; relax for none
  CHECK(out.built + out.reused == (plan.solver == "relax" ? 0 : out.solves));
  CHECK(out.built == cache.setups()->shapes());
  return out;
}

size_t compare_plan(const Plan& plan, size_t kept = 1) { return compare_runs(plan, kept).rows; }

Plan finger_plan() {
  Plan plan;
  plan.files.push_back(FilePlan{
      kFinger, {{"topology", {"winslow", "garcia_elias"}}, {"layout", {"m2a", "m2b"}}}, ""});
  return plan;
}

}  // namespace

TEST_CASE("cached runs equal per-run compiles: variants x geometry params x every case",
          "[batch][cache]") {
  Plan plan = finger_plan();
  plan.params.push_back(ParamAxis{"t_B", "", {0.3, 0.35, 0.4}, Dist::none, 0, 0});
  plan.params.push_back(ParamAxis{"shift_F", "mm", {-1, 0.5}, Dist::none, 0, 0});
  plan.sets = {"t_A=0.2"};  // a fixed --set given to every run
  const size_t rows = compare_plan(plan);
  CHECK(rows > plan.total() * 3);  // three cases with several tensions each
}

TEST_CASE("cached runs reuse newton's set-up across params, one per shape across variants",
          "[batch][cache][setup]") {
  Plan params;  // numbers only: every case's set-up built once, then reused by every run
  params.files.push_back(FilePlan{kFinger, {}, ""});
  params.params.push_back(ParamAxis{"t_B", "", {0.3, 0.32, 0.34, 0.36, 0.38}, Dist::none, 0, 0});
  params.params.push_back(ParamAxis{"shift_F", "mm", {-1, 0, 0.5}, Dist::none, 0, 0});
  const Compared p = compare_runs(params);
  CHECK(p.solves == params.total() * 3);
  CHECK(p.built >= 1);
  CHECK(p.built <= 3);  // at most one per case
  CHECK(p.reused == p.solves - p.built);

  Plan mixed = finger_plan();  // 4 topology / layout variants, interleaved with the params
  mixed.params = params.params;
  const Compared m = compare_runs(mixed);
  CHECK(m.solves == mixed.total() * 3);
  CHECK(m.built > p.built);  // the variants' networks differ: set-ups of their own
  CHECK(m.built <= 4 * 3);   // at most one per variant and case
  CHECK(m.reused >= m.solves - 12);
}

TEST_CASE("cached runs equal per-run compiles: sampled params, chosen cases, failures",
          "[batch][cache]") {
  Plan plan = finger_plan();
  plan.params.push_back(ParamAxis{"t_G", "", {}, Dist::uniform, 0.2, 0.3});
  plan.params.push_back(ParamAxis{"phi_F", "deg", {}, Dist::normal, 60, 5});
  plan.samples = 3;
  plan.seed = 7;
  plan.cases = {"II", "nonesuch"};  // an unknown case is a failure row
  compare_plan(plan);
  plan.cases.clear();
  plan.table = "joints";
  compare_plan(plan);
}

TEST_CASE("cached runs equal per-run compiles: a compile error and a second file",
          "[batch][cache]") {
  Plan plan;
  plan.files.push_back(FilePlan{kRhombus, {}, ""});
  plan.files.push_back(FilePlan{kFinger, {}, ""});
  plan.params.push_back(ParamAxis{"tendon_L", "mm", {44, 45}, Dist::none, 0, 0});
  // finger.sinew has no param tendon_L: its runs fail to compile, with the same message
  Plan relax = plan;
  relax.solver = "relax";
  compare_plan(plan, 2);
  compare_plan(relax, 2);
  RunCache cache;
  const RunOutcome failed = execute_run(plan, run_key(plan, 2), &cache);
  CHECK(failed.failed);
  CHECK(failed.rows.at(0).status == "compile_error");
}

TEST_CASE("a file whose parse reports something is compiled per run, with the same rows",
          "[batch][cache]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "sinew_cache_test";
  fs::create_directories(dir);
  const fs::path broken = dir / "broken.sinew";
  std::ofstream(broken) << "param L = 40mm\nA = JOINT 0 0 0 1 /GROUNDED\nB = JOINT (\n";
  Plan plan;
  plan.files.push_back(FilePlan{broken.string(), {}, ""});
  plan.params.push_back(ParamAxis{"L", "mm", {40, 41}, Dist::none, 0, 0});
  compare_plan(plan, 0);
  RunCache cache;
  const RunOutcome out = execute_run(plan, run_key(plan, 0), &cache);
  CHECK(out.rows.at(0).status == "compile_error");
  fs::remove_all(dir);
}
