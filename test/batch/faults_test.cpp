// `sinew batch` when its output misbehaves: a file-size limit (as a full disk would), a second
// writer on the same table, a FIFO, /dev/null, a run cut short; and what it says while it
// runs (progress off a terminal, each failure as it happens). Small batches of
// examples/batch/rhombus.sinew (8 runs of 7 rows).
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>
#include <string>

#include "test/common/run_shell.hpp"

namespace fs = std::filesystem;

namespace {

using sinew_test::Outcome;
using sinew_test::scratch;
using sinew_test::shell;
using sinew_test::slurp;
using sinew_test::write;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

std::string path(const std::string& name) { return (scratch() / name).string(); }

const std::string kModel = fs::absolute("examples/batch/rhombus.sinew").string();
const std::string kSweep =
    "\"$SINEW\" batch " + kModel + " --param tendon_L=43mm:46mm:4 --param muscle_L=44mm,45mm";

// The complete table of kSweep, written once.
const std::string& full_table() {
  static const std::string table = [] {
    Outcome r = shell(kSweep + " -o full.csv");
    REQUIRE(r.exit == 0);
    return slurp(path("full.csv"));
  }();
  return table;
}

// The lines of a table end where whole runs end: every run's rows are there.
size_t lines_of(const std::string& text) { return static_cast<size_t>(count(text, "\n")); }

}  // namespace

TEST_CASE("a file-size limit stops the batch at once (exit 2); --resume then completes it",
          "[batch][faults]") {
  const std::string& whole = full_table();
  REQUIRE(whole.size() > 4096);
  // 8 blocks of 512 bytes: the limit falls inside some run's rows.
  Outcome cut = shell("ulimit -f 8\n" + kSweep + " -j 2 -o limited.csv");
  INFO(cut.err);
  CHECK(cut.exit == 2);
  CHECK(count(cut.err, "E0006") == 1);  // stopped at the first failed write, not once per run
  CHECK(has(cut.err, "File too large"));
  CHECK(has(cut.err, "--resume"));
  std::string part = slurp(path("limited.csv"));
  CHECK(part.size() < whole.size());
  CHECK(whole.compare(0, part.size(), part) == 0);  // a prefix of the table...
  CHECK(part.back() == '\n');
  size_t rows = lines_of(part) - 2;
  CHECK(rows % 7 == 0);  // ...of whole runs only
  Outcome resumed = shell(kSweep + " --resume -o limited.csv");
  INFO(resumed.err);
  CHECK(resumed.exit == 0);
  CHECK(has(resumed.err, std::to_string(rows / 7) + " already there"));
  CHECK(slurp(path("limited.csv")) == whole);
}

TEST_CASE("--resume redoes a last run cut short at a line's end", "[batch][faults]") {
  const std::string& whole = full_table();
  // The header, runs 0 and 1, and 6 of run 2's 7 rows: every line whole.
  size_t at = 0;
  for (size_t i = 0; i < 2 + 7 + 7 + 6; ++i) at = whole.find('\n', at) + 1;
  write(path("cut.csv"), whole.substr(0, at));
  Outcome r = shell(kSweep + " --resume -o cut.csv");
  INFO(r.err);
  CHECK(r.exit == 0);
  CHECK(has(r.err, "6 of 6 runs"));
  CHECK(has(r.err, "2 already there"));
  CHECK(has(r.err, "cut short"));
  CHECK(slurp(path("cut.csv")) == whole);
}

TEST_CASE("a second writer on a locked table is refused; the table is left intact",
          "[batch][faults]") {
  const std::string& whole = full_table();
  write(path("locked.csv"), whole);
  int fd = ::open(path("locked.csv").c_str(), O_RDWR);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);  // as a running batch holds it
  for (std::string extra : {"", " --resume"}) {
    Outcome r = shell(kSweep + extra + " -o locked.csv");
    CHECK(r.exit == 2);
    CHECK(has(r.err, "E0006"));
    CHECK(has(r.err, "another sinew batch is writing it"));
    CHECK(slurp(path("locked.csv")) == whole);
  }
  ::close(fd);
  CHECK(shell(kSweep + " -o locked.csv").exit == 0);
}

TEST_CASE("merge into a table a batch is writing is refused; the table is left intact",
          "[batch][faults]") {
  const std::string& whole = full_table();
  write(path("shard.csv"), whole);
  write(path("busy.csv"), "a batch is writing this\n");
  int fd = ::open(path("busy.csv").c_str(), O_RDWR);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);  // as a running batch holds it
  Outcome r = shell("\"$SINEW\" merge busy.csv shard.csv");
  CHECK(r.exit == 2);
  CHECK(has(r.err, "E0006"));
  CHECK(slurp(path("busy.csv")) == "a batch is writing this\n");
  ::close(fd);
  r = shell("\"$SINEW\" merge busy.csv shard.csv");
  INFO(r.err);
  CHECK(r.exit == 0);
  CHECK(slurp(path("busy.csv")) == whole);
}

TEST_CASE("two shards started on one -o at once: one table, never a mix", "[batch][faults]") {
  Outcome r = shell(kSweep + " --shard 0/2 -o both.csv 2>a.err & " + kSweep +
                    " --shard 1/2 -o both.csv 2>b.err; b=$?; wait $!; a=$?; "
                    "cat a.err b.err >&2; echo $a $b");
  std::string text = slurp(path("both.csv"));
  std::string a = slurp(path("a.err")), b = slurp(path("b.err"));
  // Either one was refused by the lock, or they ran one after the other: the table is one
  // shard's, whole (7 rows a run, 4 runs).
  bool refused = has(a, "another sinew batch is writing it") || has(b, "another sinew batch");
  if (refused) CHECK((r.out == "0 2\n" || r.out == "2 0\n"));
  CHECK(lines_of(text) == 2 + 4 * 7);
  CHECK(count(text, "\"shard\":[0,2]") + count(text, "\"shard\":[1,2]") == 1);
  CHECK(count(text, std::string(1, '\0')) == 0);
}

TEST_CASE("the table goes through a FIFO and into /dev/null, which stay what they are",
          "[batch][faults]") {
  fs::remove(path("table.fifo"));
  Outcome r = shell("mkfifo table.fifo\ncat table.fifo > from_fifo.csv &\n" + kSweep +
                    " -o table.fifo\ns=$?\nwait\nexit $s");
  INFO(r.err);
  CHECK(r.exit == 0);
  CHECK(fs::is_fifo(path("table.fifo")));
  CHECK(slurp(path("from_fifo.csv")) == full_table());
  CHECK(shell(kSweep + " -o /dev/null").exit == 0);
  CHECK(fs::is_character_file("/dev/null"));
  Outcome resume = shell(kSweep + " --resume -o /dev/null");
  CHECK(resume.exit == 2);
  CHECK(has(resume.err, "not a regular file"));
  CHECK(fs::is_character_file("/dev/null"));
}

TEST_CASE("off a terminal: progress lines (log, json) and each failure as it happens",
          "[batch][faults]") {
  const std::string sweep = "\"$SINEW\" batch " + kModel + " --param muscle_L=45mm,-1mm,46mm -j 1";
  Outcome json = shell(sweep + " --progress json --progress-interval 0.001 -o p.csv");
  CHECK(json.exit == 3);
  CHECK(has(json.err, "{\"sinew_batch_progress\":1,\"done\":3,\"total\":3,\"failed\":1,"));
  CHECK(has(json.err, "\"finished\":true}"));
  // Run 1's failure is printed before the progress of run 2, not at the end.
  size_t failure = json.err.find("E0027");
  size_t later = json.err.find("\"done\":3");
  REQUIRE(failure != std::string::npos);
  CHECK(failure < later);
  Outcome log = shell(sweep + " --progress log --progress-interval 0.001 -o p.csv");
  CHECK(has(log.err, "/3 runs\n"));  // `batch: 0/3 runs`, then with a rate once runs are done
  CHECK(has(log.err, "batch: 3 of 3 runs written"));
  CHECK_FALSE(has(log.err, "\r"));
  Outcome none = shell(sweep + " --no-progress -o p.csv");
  CHECK_FALSE(has(none.err, "sinew_batch_progress"));
  CHECK(has(none.err, "E0027"));  // failures are not progress: always shown
  CHECK(shell(sweep + " --progress sometimes").exit == 2);
}

TEST_CASE("--dry-run plans without running or writing", "[batch][faults]") {
  fs::remove(path("dry.csv"));
  Outcome r = shell("\"$SINEW\" batch " + kModel +
                    " --param tendon_L=40mm:50mm:1000 --param muscle_L=40mm:50mm:10000 "
                    "--shard 3/4 --dry-run -o dry.csv");
  INFO(r.err);
  CHECK(r.exit == 0);
  CHECK(has(r.err, "10000000 runs planned, 2500000 in shard 3/4"));
  CHECK_FALSE(fs::exists(path("dry.csv")));
}

TEST_CASE("a failed compare sample says why, in its row and on stderr", "[compare][faults]") {
  // One iteration cannot reach equilibrium: every sample fails, each with its reason.
  const std::string compare =
      "\"$SINEW\" compare " + fs::absolute("studies/extensor/finger.sinew").string() +
      " --reference " + fs::absolute("studies/extensor/paper_table.csv").string() +
      " --model1 topology=winslow --model2 topology=garcia_elias --findings " +
      fs::absolute("studies/extensor/findings.json").string() +
      " --samples 2 --seed 7 --perturb shift_F --max-iterations 1";
  Outcome r = shell(compare + " --format csv");
  INFO(r.err);
  CHECK(r.exit == 3);
  std::istringstream rows(r.out);
  std::string header, first;
  std::getline(rows, header);
  std::getline(rows, first);
  CHECK(header.ends_with(",shift_F_mm,reason"));
  CHECK(first.rfind("0,0,", 0) == 0);
  CHECK(has(first, "case "));
  CHECK(has(first, " S700"));  // the solver's diagnostic code
  CHECK(has(r.err, "compare: sample 0 (--set shift_F="));
  CHECK(has(r.err, "compare: sample 1 (--set shift_F="));
  CHECK(has(r.err, "failed: model `"));
}
