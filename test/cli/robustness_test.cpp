// The sinew binary on hostile input: each case ends in a diagnostic with a code and the exit
// code of CLI.md, or a correct result; never a crash (a signal) or a hang. Inputs are generated
// at test time into a temporary directory.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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

}  // namespace

TEST_CASE("a missing file is E0001, exit 2", "[cli][robust]") {
  Outcome o = sinew("check --color=never '" + (scratch() / "nope.sinew").string() + "'");
  CHECK(o.exit == 2);
  CHECK(has(o.err, "error[E0001]"));
  o = sinew("run --color=never '" + (scratch() / "nope.sinew").string() + "'");
  CHECK(o.exit == 2);
  CHECK(o.out.empty());
}

TEST_CASE("a directory is E0002, exit 2", "[cli][robust]") {
  Outcome o = sinew("check --color=never '" + scratch().string() + "'");
  CHECK(o.exit == 2);
  CHECK(has(o.err, "error[E0002]"));
}

TEST_CASE("an empty file compiles to an empty model", "[cli][robust]") {
  write(scratch() / "empty.sinew", "");
  Outcome o = sinew("check --color=never '" + (scratch() / "empty.sinew").string() + "'");
  CHECK(o.exit == 0);
  CHECK_FALSE(has(o.err, "error"));
}

TEST_CASE("binary bytes are a coded error, exit 1", "[cli][robust]") {
  std::string bytes;
  for (int i = 0; i < 4096; ++i) bytes += static_cast<char>((i * 7919 + 13) % 256);
  write(scratch() / "binary.sinew", bytes);
  Outcome o = sinew("check --color=never '" + (scratch() / "binary.sinew").string() + "'");
  CHECK(o.exit == 1);
  CHECK(has(o.err, "error[E01"));
}

TEST_CASE("a 100 MB line gives a short diagnostic", "[cli][robust]") {
  {
    std::ofstream out(scratch() / "long.sinew", std::ios::binary);
    out << "J1 = JOINT 0 0 0 1 ";
    std::string chunk(1 << 20, 'x');
    for (int i = 0; i < 100; ++i) out << chunk;
    out << "\n";
  }
  Outcome o = sinew("check --color=never '" + (scratch() / "long.sinew").string() + "'");
  CHECK(o.exit == 1);
  CHECK(has(o.err, "error["));
  CHECK(o.err.size() < 20000);  // the line is windowed around the caret, not printed whole
  fs::remove(scratch() / "long.sinew");
}

TEST_CASE("10^6 statements compile", "[cli][robust]") {
  {
    std::ofstream out(scratch() / "big.sinew");
    const int joints = 500000;
    for (int i = 0; i < joints; ++i) out << "J" << i << " = JOINT " << i << " 0 0 1 /GROUNDED\n";
    for (int i = 0; i + 1 < joints; ++i)
      out << "T" << i << " = TENDON J" << i << " J" << i + 1 << " 1 1e9 0.5\n";
    out << "T" << joints << " = TENDON J0 J2 2 1e9 0.5\n";
  }
  // `ir` compiles and verifies (linear time; lint over 10^6 statements is left to bench/).
  Outcome o = sinew("ir --color=never '" + (scratch() / "big.sinew").string() + "'");
  CHECK(o.exit == 0);
  CHECK(has(o.out, "node #499999 `J499999` grounded"));
  fs::remove(scratch() / "big.sinew");
}

TEST_CASE("1e999 and nan are coded errors, never NaN in output", "[cli][robust]") {
  write(scratch() / "huge.sinew", "J1 = JOINT 1e999 0 0 1\n");
  Outcome o = sinew("check --color=never '" + (scratch() / "huge.sinew").string() + "'");
  CHECK(o.exit == 1);
  CHECK(has(o.err, "error["));
  write(scratch() / "nan.sinew", "J1 = JOINT nan 0 0 1\n");
  o = sinew("run --format json --color=never '" + (scratch() / "nan.sinew").string() + "'");
  CHECK(o.exit == 1);
  CHECK(has(o.err, "error["));
  CHECK_FALSE(has(o.out, "nan"));
}

TEST_CASE("usage errors exit 2; --version, help and explain exit 0", "[cli][robust]") {
  CHECK(sinew("").exit == 2);
  CHECK(sinew("frobnicate").exit == 2);
  CHECK(sinew("run").exit == 2);
  CHECK(sinew("run x.sinew --format yaml").exit == 2);
  Outcome v = sinew("--version");
  CHECK(v.exit == 0);
  CHECK(has(v.out, "sinew "));
  CHECK(sinew("help").exit == 0);
  CHECK(has(sinew("help run").out, "--solver"));
  Outcome e = sinew("explain E0001");
  CHECK(e.exit == 0);
  CHECK(has(e.out, "E0001 (file-not-found): error"));
  Outcome bad = sinew("explain --color=never E0O01");
  CHECK(bad.exit == 2);
  CHECK(has(bad.err, "did you mean `E0001`?"));
  Outcome w = sinew("check --color=never -Wno-unused-thing x.sinew");
  CHECK(w.exit == 2);
  CHECK(has(w.err, "error[E0007]"));
}

TEST_CASE("bad --set, --case and -o are usage errors", "[cli][robust]") {
  write(scratch() / "v.sinew",
        "A = JOINT -10 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1 /GROUNDED\nC = JOINT 0 -5 0 1\n"
        "AC = TENDON A C 11 1e9 0.5\nBC = TENDON B C 11 1e9 0.5\n");
  std::string file = "'" + (scratch() / "v.sinew").string() + "'";
  Outcome o = sinew("run --color=never " + file + " --set nonsense");
  CHECK(o.exit == 2);
  CHECK(has(o.err, "error[E0005]"));
  o = sinew("run --color=never " + file + " --case nosuch");
  CHECK(o.exit == 2);
  CHECK(has(o.err, "has no case `nosuch`"));
  o = sinew("run --color=never " + file + " -o '" + (scratch() / "no" / "dir.txt").string() + "'");
  CHECK(o.exit == 2);
  CHECK(has(o.err, "error[E0006]"));
}

namespace {
const char* const kVCable =
    "A = JOINT -10 0 0 1 /GROUNDED\nB = JOINT 10 0 0 1 /GROUNDED\nC = JOINT 0 -5 0 1\n"
    "AC = TENDON A C 11 1e9 0.5\nBC = TENDON B C 11 1e9 0.5\n";

/// `cat INPUT | sinew ARGS`: standard input is a pipe, as in a shell pipeline.
Outcome pipe_into_sinew(const fs::path& input, const std::string& args) {
  return sinew_test::run_captured("cat '" + input.string() + "' | '" + SINEW_BINARY + "' " + args);
}
}  // namespace

// Issue 13: `-` was E0001 and a pipe path (/dev/stdin, `<(...)`) an internal error E0009.
TEST_CASE("a model from standard input: `-`, /dev/stdin through a pipe", "[cli][robust]") {
  write(scratch() / "stdin.sinew", kVCable);
  const fs::path model = scratch() / "stdin.sinew";
  Outcome dash = pipe_into_sinew(model, "run --color=never -");
  CHECK(dash.exit == 0);
  CHECK(has(dash.out, "AC"));
  CHECK_FALSE(has(dash.err, "error["));
  Outcome dev = pipe_into_sinew(model, "run --color=never /dev/stdin");
  CHECK(dev.exit == 0);
  CHECK(dev.out == dash.out);
  Outcome check = pipe_into_sinew(model, "check --color=never -");
  CHECK(check.exit == 0);
  // A mistake read from stdin is shown with its caret under the name <stdin>.
  write(scratch() / "stdin_bad.sinew", "A = JOINT 0 0 0 1\nAB = TENDON A Q 10 1e9 0.5\n");
  Outcome bad = pipe_into_sinew(scratch() / "stdin_bad.sinew", "check --color=never -");
  CHECK(bad.exit == 1);
  CHECK(has(bad.err, "<stdin>:2:"));
  CHECK(has(bad.err, "error[E0201]"));
}

TEST_CASE("a read error is E0003, not an empty file", "[cli][robust]") {
  Outcome o = sinew("check --color=never /proc/self/mem");
  CHECK(o.exit == 2);
  CHECK(has(o.err, "error[E0003]"));
  write(scratch() / "imports_mem.sinew", "import \"/proc/self/mem\"\n");
  o = sinew("check --color=never '" + (scratch() / "imports_mem.sinew").string() + "'");
  CHECK(o.exit == 1);
  CHECK(has(o.err, "error[E0350]"));
  CHECK(has(o.err, "cannot read"));
}

TEST_CASE("a byte-order mark is accepted; JSON output stays UTF-8", "[cli][robust]") {
  write(scratch() / "bom.sinew", std::string("\xEF\xBB\xBF") + kVCable);
  Outcome o = sinew("check --color=never '" + (scratch() / "bom.sinew").string() + "'");
  CHECK(o.exit == 0);
  CHECK_FALSE(has(o.err, "error"));
  // A Latin-1 byte in a comment is E0101, and the JSON that quotes the line is still UTF-8.
  write(scratch() / "latin1.sinew", "A = JOINT 0 0 0 1 % caf\xE9\n");
  o = sinew("check --diagnostics-format json '" + (scratch() / "latin1.sinew").string() + "'");
  CHECK(o.exit == 1);
  CHECK(has(o.err, "E0101"));
  CHECK_FALSE(has(o.err, "\xE9"));
}

TEST_CASE("non-finite or out-of-range solver options are rejected", "[cli][robust]") {
  write(scratch() / "opts.sinew", kVCable);
  const std::string file = "'" + (scratch() / "opts.sinew").string() + "'";
  for (const char* bad : {"--threshold nan", "--threshold inf", "--threshold -1", "--threshold 0",
                          "--under-relaxation nan", "--under-relaxation 2"}) {
    Outcome o = sinew("run --solver relax --color=never " + file + " " + bad);
    INFO(bad << "\n" << o.err);
    CHECK(o.exit == 2);
    CHECK(o.out.empty());
  }
  CHECK(sinew("run --solver relax " + file + " --threshold 0.1").exit == 0);
}
