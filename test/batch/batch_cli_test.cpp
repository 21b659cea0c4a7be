// `sinew batch` and `sinew merge` end to end, on examples/batch/rhombus.sinew (and copies of
// it written at test time): the same table for any --jobs, failures kept as rows, --resume
// keeping finished runs, shards + merge equal to the unsharded table, sampling by seed.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "test/common/run_sinew.hpp"

namespace fs = std::filesystem;

namespace {

using sinew_test::Outcome;
using sinew_test::scratch;
using sinew_test::slurp;
using sinew_test::write;
Outcome sinew(const std::string& args) { return sinew_test::run(args); }

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string path(const std::string& name) { return (scratch() / name).string(); }

const std::string kModel = "examples/batch/rhombus.sinew";
// 4 tendon lengths x 2 muscle lengths = 8 runs of 7 elements.
const std::string kSweep = kModel + " --param tendon_L=43mm:46mm:4 --param muscle_L=44mm,45mm";

}  // namespace

TEST_CASE("the table is the same for --jobs 1 and 2, in csv and jsonl", "[batch][cli]") {
  for (std::string format : {"csv", "jsonl"}) {
    auto one =
        sinew("batch " + kSweep + " --format " + format + " -j 1 -o " + path("j1." + format));
    auto two =
        sinew("batch " + kSweep + " --format " + format + " -j 2 -o " + path("j2." + format));
    INFO(one.err);
    REQUIRE(one.exit == 0);
    REQUIRE(two.exit == 0);
    std::string a = slurp(path("j1." + format)), b = slurp(path("j2." + format));
    CHECK(a == b);
    auto ls = lines(a);
    CHECK(ls.size() == (format == "csv" ? 2u : 1u) + 8u * 7u);
    CHECK_FALSE(has(one.err, "\r"));  // no progress bar when stderr is not a terminal
    CHECK(has(one.err, "8 of 8 runs"));
  }
  // The rows carry the run's values; the tension equals `sinew run` with the same --set.
  auto table = lines(slurp(path("j1.csv")));
  CHECK(table[1] ==
        "run,file,param.tendon_L_mm,param.muscle_L_mm,case,element,kind,tension_N,"
        "slack,converged,residual_N,iterations,status,message,run_rows");
  CHECK(table[2].rfind("0," + kModel + ",43,44,default,PL,tendon,", 0) == 0);
  CHECK(table.back().rfind("7," + kModel + ",46,45,default,QM,muscle,", 0) == 0);
  auto run = sinew("run " + kModel + " --set tendon_L=46mm --set muscle_L=45mm --format json");
  REQUIRE(run.exit == 0);
  auto j = nlohmann::json::parse(run.out);
  double qm = j["cases"][0]["elements"][6]["tension_N"].get<double>();
  std::string last = table.back();
  size_t at = std::string("7," + kModel + ",46,45,default,QM,muscle,").size();
  CHECK(std::stod(last.substr(at)) == Approx(qm).epsilon(1e-12));
}

TEST_CASE("a run that fails is kept as a row with its diagnostic; exit 3", "[batch][cli]") {
  auto r =
      sinew("batch " + kModel + " --param muscle_L=45mm,-1mm,46mm -j 2 -o " + path("fail.csv"));
  CHECK(r.exit == 3);
  CHECK(has(r.err, "E0027"));
  CHECK(has(r.err, "run 1 (file=" + kModel + ", muscle_L_mm=-1)"));
  auto ls = lines(slurp(path("fail.csv")));
  REQUIRE(ls.size() == 2u + 7u + 1u + 7u);
  CHECK(ls[2].rfind("0,", 0) == 0);
  CHECK(has(ls[9], "1," + kModel + ",-1,,,,,,false,,,compile_error,E0206 "));
  CHECK(ls[10].rfind("2,", 0) == 0);
  CHECK(has(ls[16], ",converged,"));
}

TEST_CASE("--resume keeps the finished runs and computes only the others", "[batch][cli]") {
  auto full = sinew("batch " + kSweep + " -o " + path("full.csv"));
  REQUIRE(full.exit == 0);
  std::string whole = slurp(path("full.csv"));
  auto ls = lines(whole);
  // An interrupted batch: the header, runs 0-2, and a torn line of run 3. Run 1's first
  // tension is changed to 999 so a recomputation would show.
  std::string partial = ls[0] + "\n" + ls[1] + "\n";
  for (size_t i = 2; i < 2 + 3 * 7; ++i) partial += ls[i] + "\n";
  std::string marked = partial;
  size_t row = marked.find("\n1,");
  size_t tension = marked.find(",tendon,", row) + 8;
  marked.replace(tension, marked.find(',', tension) - tension, "999");
  write(path("resume.csv"), marked + ls[2 + 21].substr(0, 10));
  auto r = sinew("batch " + kSweep + " --resume -o " + path("resume.csv"));
  INFO(r.err);
  REQUIRE(r.exit == 0);
  CHECK(has(r.err, "5 of 5 runs"));
  CHECK(has(r.err, "3 already there"));
  std::string expected = whole;
  expected.replace(0, partial.size(), marked);
  CHECK(slurp(path("resume.csv")) == expected);
  // Everything done: nothing runs.
  fs::create_directories(scratch() / "m");
  fs::copy_file(kModel, scratch() / "m" / "r.sinew", fs::copy_options::overwrite_existing);
  std::string sweep = path("m/r.sinew") + " --param tendon_L=43mm,44mm";
  REQUIRE(sinew("batch " + sweep + " -o " + path("done.csv")).exit == 0);
  std::string before = slurp(path("done.csv"));
  auto again = sinew("batch " + sweep + " --resume -o " + path("done.csv"));
  CHECK(again.exit == 0);
  CHECK(has(again.err, "0 of 0 runs"));
  CHECK(slurp(path("done.csv")) == before);
}

TEST_CASE("--resume and merge refuse tables of a model edited since", "[batch][cli]") {
  // 12 runs; keep 6, change a modulus of the model, resume: a refusal, the table untouched.
  fs::create_directories(scratch() / "edit");
  const fs::path model = scratch() / "edit" / "r.sinew";
  fs::copy_file(kModel, model, fs::copy_options::overwrite_existing);
  std::string sweep =
      model.string() + " --param tendon_L=43mm:46mm:4 --param muscle_L=44mm,45mm,46mm";
  REQUIRE(sinew("batch " + sweep + " -o " + path("edit.csv")).exit == 0);
  REQUIRE(sinew("batch " + sweep + " --shard 0/2 -o " + path("edit0.csv")).exit == 0);
  auto ls = lines(slurp(path("edit.csv")));
  std::string kept;
  for (size_t i = 0; i < 2 + 6 * 7; ++i) kept += ls[i] + "\n";
  write(path("edit.csv"), kept);
  std::string text = slurp(model);
  size_t at = text.find("PL = TENDON P L tendon_L 1e+009");
  REQUIRE(at != std::string::npos);
  text.replace(at, 31, "PL = TENDON P L tendon_L 2e+009");
  write(model, text);
  auto r = sinew("batch " + sweep + " --resume -o " + path("edit.csv"));
  CHECK(r.exit == 2);
  CHECK(has(r.err, "E0023"));
  CHECK(has(r.err, "`" + model.string() + "` (or a file it imports) was edited"));
  CHECK(slurp(path("edit.csv")) == kept);
  // A shard of the edited model does not merge with one of the old.
  REQUIRE(sinew("batch " + sweep + " --shard 1/2 -o " + path("edit1.csv")).exit == 0);
  auto m = sinew("merge " + path("edit_m.csv") + " " + path("edit0.csv") + " " + path("edit1.csv"));
  CHECK(m.exit == 1);
  CHECK(has(m.err, "E0024"));
  CHECK(has(m.err, "was edited"));
}

TEST_CASE("--resume refuses a table of another batch", "[batch][cli]") {
  REQUIRE(sinew("batch " + kSweep + " -o " + path("other.csv")).exit == 0);
  auto r = sinew("batch " + kModel + " --param tendon_L=40mm --resume -o " + path("other.csv"));
  CHECK(r.exit == 2);
  CHECK(has(r.err, "E0023"));
  auto fmt = sinew("batch " + kSweep + " --format jsonl --resume -o " + path("other.csv"));
  CHECK(fmt.exit == 2);
  CHECK(has(fmt.err, "E0023"));
}

TEST_CASE("shards merged are the unsharded table; a missing or doubled shard is named",
          "[batch][cli]") {
  for (std::string format : {"csv", "jsonl"}) {
    std::string f = " --format " + format;
    REQUIRE(sinew("batch " + kSweep + f + " -o " + path("all." + format)).exit == 0);
    std::string shards;
    for (int k = 0; k < 3; ++k) {
      std::string out = path("s" + std::to_string(k) + "." + format);
      REQUIRE(
          sinew("batch " + kSweep + f + " --shard " + std::to_string(k) + "/3 -o " + out).exit ==
          0);
      shards += " " + out;
    }
    auto m = sinew("merge " + path("merged." + format) + shards);
    INFO(m.err);
    REQUIRE(m.exit == 0);
    CHECK(slurp(path("merged." + format)) == slurp(path("all." + format)));
  }
  auto missing = sinew("merge " + path("m.csv") + " " + path("s0.csv") + " " + path("s2.csv"));
  CHECK(missing.exit == 1);
  CHECK(has(missing.err, "E0025"));
  CHECK(has(missing.err, "3 of the batch's 8 runs are in none"));
  CHECK(
      has(missing.err, "run 1 (file=" + kModel + ", tendon_L_mm=43, muscle_L_mm=45) (shard 1/3)"));
  CHECK_FALSE(fs::exists(path("m.csv")));
  auto doubled = sinew("merge " + path("m.csv") + " " + path("s0.csv") + " " + path("s1.csv") +
                       " " + path("s2.csv") + " " + path("s1.csv"));
  CHECK(doubled.exit == 1);
  CHECK(has(doubled.err, "E0026"));
  REQUIRE(
      sinew("batch " + kModel + " --param tendon_L=40mm --shard 0/3 -o " + path("x.csv")).exit ==
      0);
  auto other = sinew("merge " + path("m.csv") + " " + path("s0.csv") + " " + path("x.csv"));
  CHECK(other.exit == 1);
  CHECK(has(other.err, "E0024"));
}

TEST_CASE("sampled values are reproducible by seed, for any --jobs", "[batch][cli]") {
  std::string s = "batch " + kModel + " --sample 6 --param 'muscle_L=uniform(44mm,46mm)' ";
  REQUIRE(sinew(s + "--seed 7 -j 1 -o " + path("a.csv")).exit == 0);
  REQUIRE(sinew(s + "--seed 7 -j 2 -o " + path("b.csv")).exit == 0);
  REQUIRE(sinew(s + "--seed 8 -j 2 -o " + path("c.csv")).exit == 0);
  CHECK(slurp(path("a.csv")) == slurp(path("b.csv")));
  CHECK(slurp(path("a.csv")) != slurp(path("c.csv")));
  auto ls = lines(slurp(path("a.csv")));
  REQUIRE(ls.size() == 2u + 6u * 7u);
  std::set<double> values;
  for (size_t i = 2; i < ls.size(); ++i) {
    size_t a = ls[i].find(',', ls[i].find(',') + 1) + 1;
    double v = std::stod(ls[i].substr(a));
    CHECK(v >= 44);
    CHECK(v < 46);
    values.insert(v);
  }
  CHECK(values.size() == 6);
}

TEST_CASE("a JSON spec gives the same table as the same batch on the command line",
          "[batch][cli]") {
  auto spec = sinew("batch --spec examples/batch/sweep.json -o " + path("spec.csv"));
  INFO(spec.err);
  REQUIRE(spec.exit == 0);
  auto cli =
      sinew("batch " + kModel +
            " --param tendon_L=43mm:46mm:4 --param muscle_L=44mm,45mm,46mm -o " + path("cli.csv"));
  REQUIRE(cli.exit == 0);
  CHECK(slurp(path("spec.csv")) == slurp(path("cli.csv")));
  write(scratch() / "bad.json", "{\"files\": [\"x.sinew\"], \"parms\": {}}");
  auto bad = sinew("batch --spec " + path("bad.json"));
  CHECK(bad.exit == 2);
  CHECK(has(bad.err, "E0021"));
  CHECK(has(bad.err, "did you mean `params`?"));
  write(scratch() / "broken.json", "{\"files\": [");
  CHECK(sinew("batch --spec " + path("broken.json")).exit == 2);
}

TEST_CASE("mistakes in the batch itself stop it before any run, exit 2", "[batch][cli]") {
  auto unit = sinew("batch " + kModel + " --param tendon_L=43mm,4cm");
  CHECK(unit.exit == 2);
  CHECK(has(unit.err, "E0020"));
  CHECK(has(unit.err, "^^^"));
  auto name = sinew("batch " + kModel + " --param tendon_l=43mm");
  CHECK(name.exit == 2);
  CHECK(has(name.err, "E0005"));
  CHECK(has(name.err, "did you mean `tendon_L`?"));
  auto noseed = sinew("batch " + kModel + " --param 'muscle_L=normal(45mm,1mm)'");
  CHECK(noseed.exit == 2);
  CHECK(has(noseed.err, "--sample"));
  auto shard = sinew("batch " + kModel + " --shard 3/3");
  CHECK(shard.exit == 2);
  CHECK(has(shard.err, "E0022"));
  auto variant = sinew("batch " + kModel + " --variant topology=all");
  CHECK(variant.exit == 2);
  CHECK(has(variant.err, "no file of the batch has a variant `topology`"));
  auto resume = sinew("batch " + kModel + " --resume");
  CHECK(resume.exit == 2);
  CHECK(unit.out.empty());
}

TEST_CASE("a case with no equilibrium is one row with its status and S700x message",
          "[batch][cli]") {
  // A load F on a node that no element holds: with F = 0 it is merely undetermined (S7004,
  // a warning: converged); with F = 1 N nothing can balance it, so there is no equilibrium.
  const std::string model = path("unbalanced.sinew");
  write(model,
        "param F = 0 N\nA = JOINT 0 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1\n"
        "T = TENDON A B 9 1e9 0.5\nO = JOINT 20 0 0 1\ncase pull {\n"
        "  load O (F * (0, 1, 0))\n}\n");
  auto r = sinew("batch " + model + " --param F=0N,1N -o " + path("mech.csv"));
  CHECK(r.exit == 3);
  auto ls = lines(slurp(path("mech.csv")));
  REQUIRE(ls.size() == 2u + 1u + 1u);
  CHECK(has(ls[2], ",converged,"));
  CHECK(has(ls[2], ",S7004 "));  // with F = 0, O carries no force: converged, with the warning
  CHECK(has(ls[2], "carries no force in case `pull`"));
  CHECK(ls[3].rfind("1," + model + ",1,pull,,,,,false,", 0) == 0);
  CHECK(has(ls[3], ",S7001 "));
  CHECK(has(r.err, "run 1 (file=" + model + ", F_N=1) failed"));
}
