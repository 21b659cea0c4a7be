// For the fault tests: a shell script run with $SINEW set to the binary under test, so that a
// test can set a file-size limit (`ulimit -f`), start a FIFO's reader or a second writer.
#pragma once
#include <cstdlib>
#include <string>

#include "test/common/run_sinew.hpp"

namespace sinew_test {

/// Runs `script` with /bin/sh in the scratch folder; its stdout and stderr are captured.
inline Outcome shell(const std::string& script) {
  ::setenv("SINEW", SINEW_BINARY, 1);
  const auto file = scratch() / "sh";
  write(file, script);
  return run_captured("cd '" + scratch().string() + "' && sh '" + file.string() + "'", "sh.");
}

}  // namespace sinew_test
