// Shared by the tests that run the `sinew` binary (SINEW_BINARY, defined per test target):
// a scratch folder per test process, file helpers, and one way to run the binary.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sinew_test {

struct Outcome {
  int exit = -1;
  std::string out, err;
};

/// A folder of this test process's own under the system temp dir.
inline std::filesystem::path scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("sinew_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

/// Runs the shell command `cmd` with its stdout and stderr captured (in files named after
/// `tag` in the scratch folder); a death by signal shows up as an exit code >= 128.
inline Outcome run_captured(const std::string& cmd, const std::string& tag = "") {
  const auto out = scratch() / (tag + "stdout"), err = scratch() / (tag + "stderr");
  const std::string full = cmd + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(full.c_str());
  Outcome o;
  o.exit = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  o.out = slurp(out);
  o.err = slurp(err);
  return o;
}

/// Runs `sinew ARGS` through the shell.
inline Outcome run(const std::string& args) {
  return run_captured(std::string("'") + SINEW_BINARY + "' " + args);
}

}  // namespace sinew_test
