// `-o` of `sinew run` (and every command that writes through cli/output.cpp) on special
// files and under faults: devices, FIFOs and /dev/stdout are written through and stay what
// they are; a regular file is replaced whole or not at all, also under a file-size limit; a
// temporary left by a killed sinew is removed.
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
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

std::string path(const std::string& name) { return (scratch() / name).string(); }

const std::string kRun =
    "\"$SINEW\" run " + fs::absolute("examples/batch/rhombus.sinew").string() + " --format json";

const std::string& expected() {
  static const std::string text = [] {
    Outcome r = shell(kRun);
    REQUIRE(r.exit == 0);
    return r.out;
  }();
  return text;
}

// A PID that no process has now.
int dead_pid() {
  for (int pid = 4'000'000;; --pid)
    if (::kill(pid, 0) != 0 && errno == ESRCH) return pid;
}

}  // namespace

TEST_CASE("run -o into a FIFO: its reader gets the text; the FIFO stays", "[cli][output]") {
  fs::remove(path("out.fifo"));
  Outcome r = shell("mkfifo out.fifo\ncat out.fifo > from_fifo.json &\n" + kRun +
                    " -o out.fifo\ns=$?\nwait\nexit $s");
  INFO(r.err);
  CHECK(r.exit == 0);
  CHECK(fs::is_fifo(path("out.fifo")));
  CHECK(slurp(path("from_fifo.json")) == expected());
}

TEST_CASE("run -o into a FIFO whose reader leaves early: E0006 and exit 2, not SIGPIPE",
          "[cli][output]") {
  // ~3000 elements: a JSON result far larger than a pipe's 64 KiB buffer, so the write is
  // still going when the reader (which takes one byte) has gone.
  std::string model = "A = JOINT 0 0 0 1 /GROUNDED\n";
  for (int i = 1; i <= 3000; ++i)
    model += "N" + std::to_string(i) + " = JOINT " + std::to_string(i) + " 0 0 0.5 /GROUNDED\n" +
             "T" + std::to_string(i) + " = TENDON A N" + std::to_string(i) + " " +
             std::to_string(i) + " 1e9 0.5\n";
  write(path("wide.sinew"), model);
  fs::remove(path("early.fifo"));
  Outcome r = shell("mkfifo early.fifo\nhead -c 1 early.fifo > /dev/null &\n\"$SINEW\" run " +
                    path("wide.sinew") + " --format json -Wno-grounded-strand -o early.fifo\n" +
                    "s=$?\nwait\nexit $s");
  INFO(r.err);
  CHECK(r.exit == 2);
  CHECK(has(r.err, "E0006"));
  CHECK(fs::is_fifo(path("early.fifo")));
}

TEST_CASE("run -o /dev/null and a private device node stay devices", "[cli][output]") {
  CHECK(shell(kRun + " -o /dev/null").exit == 0);
  CHECK(fs::is_character_file("/dev/null"));
  fs::remove(path("null"));
  if (::mknod(path("null").c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {  // needs CAP_MKNOD
    CHECK(shell(kRun + " -o null").exit == 0);
    CHECK(fs::is_character_file(path("null")));
  }
}

TEST_CASE("run -o /dev/stdout writes to stdout, also when it is a file opened by >>",
          "[cli][output]") {
  write(path("appended.json"), "before\n");
  Outcome r = shell(kRun + " -o /dev/stdout >> appended.json");
  CHECK(r.exit == 0);
  CHECK(slurp(path("appended.json")) == "before\n" + expected());
  CHECK(fs::is_symlink("/dev/stdout"));
  Outcome piped = shell(kRun + " -o /dev/stdout | cat");
  CHECK(piped.out == expected());
  Outcome dash = shell(kRun + " -o -");
  CHECK(dash.out == expected());
}

TEST_CASE("run -o through a symlink replaces its target and keeps the link", "[cli][output]") {
  write(path("target.json"), "old\n");
  fs::remove(path("link.json"));
  fs::create_symlink(path("target.json"), path("link.json"));
  CHECK(shell(kRun + " -o link.json").exit == 0);
  CHECK(fs::is_symlink(path("link.json")));
  CHECK(slurp(path("target.json")) == expected());
}

TEST_CASE("run -o under a file-size limit: exit 2, the old file intact, no temporary left",
          "[cli][output]") {
  REQUIRE(expected().size() > 512);
  write(path("kept.json"), "the previous result\n");
  Outcome r = shell("ulimit -f 1\n" + kRun + " -o kept.json");
  INFO(r.err);
  CHECK(r.exit == 2);
  CHECK(has(r.err, "E0006"));
  CHECK(has(r.err, "File too large"));
  CHECK(slurp(path("kept.json")) == "the previous result\n");
  for (const auto& e : fs::directory_iterator(scratch()))
    CHECK_FALSE(has(e.path().filename().string(), "kept.json.tmp-"));
}

TEST_CASE("a temporary left by a killed sinew is removed by the next write", "[cli][output]") {
  std::string stale = path("result.json.tmp-" + std::to_string(dead_pid()));
  std::string alive = path("result.json.tmp-" + std::to_string(::getpid()));  // still running
  write(stale, "half a resu");
  write(alive, "another writer's");
  CHECK(shell(kRun + " -o result.json").exit == 0);
  CHECK(slurp(path("result.json")) == expected());
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(alive));
}
