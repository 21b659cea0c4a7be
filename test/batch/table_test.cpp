// The table's header and rows, written and read back (resume and merge depend on it).
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "batch/batch_table.hpp"

using namespace sinew::cli::batch;

namespace {

Plan plan() {
  Plan p;
  p.files = {{"m.sinew", {{"topology", {"a", "b"}}}, {}}};
  p.params = {{"L", "mm", {10, 20}, Dist::none, 0, 0}};
  return p;
}

std::vector<Row> solved() {
  Row r;
  r.case_name = "I";
  r.element = "PL";
  r.kind = "tendon";
  r.tension = 5.25;
  r.slack = false;
  r.converged = true;
  r.residual = 1e-10;
  r.iterations = 7;
  r.status = "converged";
  Row s = r;
  s.element = "x,\"y\"";  // needs quoting
  s.tension = 0;
  s.slack = true;
  return {r, s};
}

std::vector<Row> failed() {
  Row r;
  r.status = "compile_error";
  r.message = "E0206 m.sinew:3:4: rest length\nmust be positive";
  return {r};
}

std::string table(Format f, const std::vector<size_t>& runs) {
  Plan p = plan();
  std::string text = header_text(p, f, Shard{});
  for (size_t r : runs) text += render_run(p, run_key(p, r), r == 2 ? failed() : solved(), f);
  return text;
}

}  // namespace

TEST_CASE("csv: a header line, the columns, one line per row", "[batch][table]") {
  std::string t = table(Format::csv, {0, 2});
  CHECK(t.rfind("# sinew-batch {", 0) == 0);
  CHECK(t.find("\nrun,file,variant.topology,param.L_mm,case,element,kind,tension_N,slack,converged,"
               "residual_N,iterations,status,message,run_rows\n") != std::string::npos);
  CHECK(t.find("\n0,m.sinew,a,10,I,PL,tendon,5.25,false,true,1e-10,7,converged,,2\n") !=
        std::string::npos);
  CHECK(t.find("\"x,\"\"y\"\"\"") != std::string::npos);
  // Run 2 is (b, 10): a failure row with no element and the message on one line.
  CHECK(t.find("\n2,m.sinew,b,10,,,,,,false,,,compile_error,E0206 m.sinew:3:4: rest length must be "
               "positive,1\n") != std::string::npos);
}

TEST_CASE("jsonl: a header object, then one object per row", "[batch][table]") {
  std::string t = table(Format::jsonl, {1});
  std::istringstream in(t);
  std::string line;
  std::getline(in, line);
  auto h = nlohmann::json::parse(line);
  CHECK(h["sinew_batch_version"] == 2);
  CHECK(h["total_runs"] == 4);
  CHECK(h["shard"] == nlohmann::json::array({0, 1}));
  std::getline(in, line);
  auto r = nlohmann::json::parse(line);
  CHECK(r["run"] == 1);
  CHECK(r["variants"]["topology"] == "a");
  CHECK(r["params"]["L_mm"] == 20);
  CHECK(r["tension_N"] == 5.25);
  CHECK(r["slack"] == false);
  CHECK(r["run_rows"] == 2);
}

TEST_CASE("a table reads back run by run, in both formats", "[batch][table]") {
  for (Format f : {Format::csv, Format::jsonl}) {
    std::string text = table(f, {0, 1, 2});
    std::string why;
    auto t = read_table(text, why);
    REQUIRE(t);
    CHECK(t->format == f);
    CHECK(t->plan_hash == plan_hash(plan()));
    CHECK(t->total_runs == 4);
    REQUIRE(t->groups.size() == 3);
    CHECK(t->groups[0].run == 0);
    CHECK_FALSE(t->groups[0].failed);
    CHECK(t->groups[2].failed);
    CHECK(t->complete_bytes == text.size());
    CHECK_FALSE(t->torn);
    CHECK(plan_json(t->plan) == plan_json(plan()));
  }
}

TEST_CASE("a torn last line drops its whole run", "[batch][table]") {
  std::string whole = table(Format::csv, {0, 1});
  std::string prefix = table(Format::csv, {0});
  // Cut inside run 1's last row: run 1 is dropped, run 0 kept.
  std::string torn = whole.substr(0, whole.size() - 5);
  std::string why;
  auto t = read_table(torn, why);
  REQUIRE(t);
  CHECK(t->torn);
  REQUIRE(t->groups.size() == 1);
  CHECK(t->complete_bytes == prefix.size());
  // Cut inside the first row of a run not yet there: every whole run is kept.
  auto next = read_table(whole + "2,m.s", why);
  REQUIRE(next);
  CHECK(next->groups.size() == 2);
  CHECK(next->complete_bytes == whole.size());
  // A torn line whose run cannot be read: every whole run is still told by its row count.
  auto unknown = read_table(whole + "2", why);
  REQUIRE(unknown);
  CHECK(unknown->groups.size() == 2);
}

TEST_CASE("a last run with fewer rows than it says is dropped; one inside is refused",
          "[batch][table]") {
  for (Format f : {Format::csv, Format::jsonl}) {
    std::string whole = table(f, {0, 1});
    std::string prefix = table(f, {0});
    // Cut after a whole line of run 1 (a write stopped by a full disk at a line's end).
    std::string cut = whole.substr(0, whole.rfind('\n', whole.size() - 2) + 1);
    std::string why;
    auto t = read_table(cut, why);
    REQUIRE(t);
    CHECK_FALSE(t->torn);
    CHECK(t->dropped == 1);
    REQUIRE(t->groups.size() == 1);
    CHECK(t->complete_bytes == prefix.size());
    // The same cut run followed by another run: not a table this sinew wrote.
    Plan p = plan();
    CHECK_FALSE(read_table(cut + render_run(p, run_key(p, 2), failed(), f), why));
    CHECK(why.find("has 1 of its 2 rows") != std::string::npos);
  }
}

TEST_CASE("what is not a batch table is refused with a reason", "[batch][table]") {
  std::string why;
  CHECK_FALSE(read_table("", why));
  CHECK_FALSE(read_table("element,tension\nPL,3\n", why));
  CHECK_FALSE(why.empty());
  std::string t = table(Format::csv, {0});
  t += "garbage line\n";
  CHECK_FALSE(read_table(t, why));
  CHECK(why.find("line") != std::string::npos);
}

TEST_CASE("--table: the entity columns of the run table, typed cells, failure rows empty",
          "[batch][table]") {
  Plan p = plan();
  p.table = "joints";
  Row r;
  r.case_name = "I";
  r.converged = true;
  r.iterations = 3;
  r.status = "converged";
  r.cells = {std::string("PIP"), std::string("P,1"), std::string("M"),  45.5, 40.0, 5.5,
             sinew::cli::Cell(), sinew::cli::Cell(), sinew::cli::Cell()};
  Row bad;
  bad.status = "compile_error";
  bad.message = "E0206 x";
  std::string csv = header_text(p, Format::csv, Shard{}) +
                    render_run(p, run_key(p, 0), {r}, Format::csv) +
                    render_run(p, run_key(p, 2), {bad}, Format::csv);
  CHECK(csv.find("\nrun,file,variant.topology,param.L_mm,case,joint,proximal,distal,flexion_deg,"
                 "start_flexion_deg,change_deg,reaction_x_N,reaction_y_N,reaction_z_N,converged,"
                 "residual_N,iterations,status,message,run_rows\n") != std::string::npos);
  CHECK(csv.find("\n0,m.sinew,a,10,I,PIP,\"P,1\",M,45.5,40,5.5,,,,true,,3,converged,,1\n") !=
        std::string::npos);
  CHECK(csv.find("\n2,m.sinew,b,10,,,,,,,,,,,false,,,compile_error,E0206 x,1\n") !=
        std::string::npos);
  std::string why;
  auto back = read_table(csv, why);
  REQUIRE(back);
  CHECK(back->plan.table == "joints");
  CHECK(back->groups.size() == 2);
  std::string jsonl = render_run(p, run_key(p, 0), {r}, Format::jsonl);
  auto j = nlohmann::json::parse(jsonl);
  CHECK(j["joint"] == "PIP");
  CHECK(j["flexion_deg"] == 45.5);
  CHECK(j["reaction_x_N"].is_null());
  CHECK_FALSE(j.contains("tension_N"));
}
