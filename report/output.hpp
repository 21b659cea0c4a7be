// Results go to stdout or to `-o FILE`. A regular file (or a new path) is written whole or not
// at all: the text goes to a temporary file beside it, which is then renamed over it. The
// temporary has a unique name and is created exclusively (O_EXCL | O_NOFOLLOW): a file or
// symlink already at some name is never opened, and concurrent writes never share one. Anything
// else — a device (/dev/null), a FIFO, /dev/stdout, /dev/fd/N — is written through, so that
// the special file stays what it is and its reader gets the text.
#pragma once
#include <string>

#include "engine/session.hpp"
#include "report/engine_names.hpp"

namespace sinew::cli {

/// Where `-o PATH` goes.
struct OutputTarget {
  enum Kind {
    descriptor,  ///< an open descriptor of ours: `-`, /dev/stdout, /dev/stderr, /dev/fd/N
    special,     ///< an existing device, FIFO or socket: opened and written through
    regular,     ///< an existing regular file (`path` is the link's target for a symlink)
    fresh,       ///< no such file yet
  };
  Kind kind = fresh;
  int fd = -1;       ///< for `descriptor`
  std::string path;  ///< for `special`, `regular` and `fresh`
  bool is_directory = false;
};
OutputTarget output_target(const std::string& path);

/// Writes `text` to stdout (`path` empty or "-") or to `path` as above. A failure is reported
/// as E0006 and leaves no partial regular file; returns false then.
bool write_output(const std::string& text, const std::string& path, Session& session);

/// Removes `PATH.tmp-PID` and `PATH.tmp-PID-UNIQUE` files left beside `path` by a sinew that was
/// killed (its PID is no longer running), so that an interrupted write does not leave litter for
/// ever.
void remove_stale_temporaries(const std::string& path);

/// write(2) of all of `text`, retrying after EINTR and short writes; false (errno set) on
/// failure. SIGXFSZ is ignored process-wide first, so a file-size limit is an error, not a
/// death.
bool write_fd(int fd, std::string_view text);

}  // namespace sinew::cli
