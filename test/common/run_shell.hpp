// For the fault tests: a shell script run with $SINEW set to the binary under test, so that a
// test can set a file-size limit (`ulimit -f`), start a FIFO's reader or a second writer.
#pragma once
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "test/common/run_sinew.hpp"

namespace sinew_test {

/// Runs `script` with /bin/sh in the scratch folder; its stdout and stderr are captured.
inline Outcome shell(const std::string& script) {
  ::setenv("SINEW", SINEW_BINARY, 1);
  const auto out = scratch() / "sh.stdout", err = scratch() / "sh.stderr", file = scratch() / "sh";
  write(file, script);
  const std::string cmd = "cd '" + scratch().string() + "' && sh '" + file.string() + "' >'" +
                          out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.exit = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  o.out = slurp(out);
  o.err = slurp(err);
  return o;
}

}  // namespace sinew_test
