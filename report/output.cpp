#include "report/output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

namespace sinew::cli {
namespace {

namespace fs = std::filesystem;

void report(Session& session, const std::string& path, const std::string& why) {
  session.diags()
      .emit_global(support::Code::output_unwritable,
                   fmt::format("cannot write `{}`: {}", path, why))
      .note("no result file was written");
}

// N of `PREFIX` followed by digits only, or -1.
int number_after(std::string_view text, std::string_view prefix) {
  if (!text.starts_with(prefix) || text.size() == prefix.size()) return -1;
  text.remove_prefix(prefix.size());
  int n = -1;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  return ec == std::errc() && end == text.data() + text.size() ? n : -1;
}

// The descriptor that a name of the shell's own streams means, or -1. These are written
// through the descriptor we already hold: opening them again would start at offset 0 of a
// file opened by `>>`, and renaming over them would replace the link.
int own_descriptor(const std::string& path) {
  if (path.empty() || path == "-" || path == "/dev/stdout") return 1;
  if (path == "/dev/stderr") return 2;
  for (std::string_view prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    int n = number_after(path, prefix);
    if (n >= 0 && ::fcntl(n, F_GETFD) != -1) return n;
  }
  return -1;
}

// The PID of a temporary `PREFIX<pid>` or `PREFIX<pid>-<unique>` (write_replacing's), or -1.
int pid_of_temporary(std::string_view name, std::string_view prefix) {
  if (!name.starts_with(prefix)) return -1;
  name.remove_prefix(prefix.size());
  const size_t dash = name.find('-');
  return number_after(name.substr(0, dash), "");
}

// A new temporary beside `path`, named `PATH.tmp-PID-N-RANDOM`: created with O_EXCL (so never
// an existing file, nor through a symlink planted at the name) and O_NOFOLLOW, mode 0644 less
// the umask. Each call has its own name, so concurrent writes of one file never share one.
int create_temporary(const std::string& path, std::string& tmp) {
  static std::atomic<unsigned> counter{0};
  static thread_local std::mt19937 random{std::random_device{}()};
  for (int attempt = 0; attempt < 100; ++attempt) {
    tmp = fmt::format("{}.tmp-{}-{}-{:08x}", path, ::getpid(), counter++, random());
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;  // errno EEXIST: a hundred names taken
}

// The atomic write: a temporary beside the target (one file system, so rename is atomic),
// flushed to disk, then renamed over it.
bool write_replacing(const std::string& text, const std::string& path, Session& session) {
  remove_stale_temporaries(path);
  std::string tmp;
  int fd = create_temporary(path, tmp);
  if (fd < 0) {
    report(session, path, std::strerror(errno));
    return false;
  }
  // A file replaced keeps its permissions (`sinew fmt` rewrites models in place).
  struct stat old {};
  bool ok = true;
  if (::stat(path.c_str(), &old) == 0) ok = ::fchmod(fd, old.st_mode & 07777) == 0;
  ok = ok && write_fd(fd, text) && ::fsync(fd) == 0;
  int saved = errno;
  ok = ::close(fd) == 0 && ok;
  if (ok && ::rename(tmp.c_str(), path.c_str()) != 0) ok = false;
  if (!ok) {
    if (saved == 0) saved = errno;
    ::unlink(tmp.c_str());
    report(session, path, std::strerror(saved));
  }
  return ok;
}

// While alive, a write to a FIFO whose reader has gone fails with EPIPE (E0006) instead of
// killing the process with SIGPIPE: the signal is blocked in this thread, and one raised by
// the write is taken off the pending set before the mask is restored.
class SigpipeBlocked {
 public:
  SigpipeBlocked() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeBlocked() {
    const timespec now{0, 0};
    while (sigtimedwait(&pipe_, nullptr, &now) > 0) {
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeBlocked(const SigpipeBlocked&) = delete;
  SigpipeBlocked& operator=(const SigpipeBlocked&) = delete;

 private:
  sigset_t pipe_{}, old_{};
};

bool write_through(const std::string& text, const std::string& path, Session& session) {
  SigpipeBlocked no_sigpipe;
  int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  bool ok = fd >= 0 && write_fd(fd, text);
  int saved = errno;
  if (fd >= 0 && ::close(fd) != 0 && ok) {
    ok = false;
    saved = errno;
  }
  if (!ok) report(session, path, std::strerror(saved));
  return ok;
}

}  // namespace

bool write_fd(int fd, std::string_view text) {
  static const bool ignored = [] {
    std::signal(SIGXFSZ, SIG_IGN);  // past RLIMIT_FSIZE, write(2) then fails with EFBIG
    return true;
  }();
  (void)ignored;
  while (!text.empty()) {
    ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) {
      errno = EIO;
      return false;
    }
    text.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

OutputTarget output_target(const std::string& path) {
  OutputTarget t;
  if (int fd = own_descriptor(path); fd >= 0) {
    t.kind = OutputTarget::descriptor;
    t.fd = fd;
    return t;
  }
  t.path = path;
  struct stat link {};
  struct stat target {};
  if (::lstat(path.c_str(), &link) != 0 || ::stat(path.c_str(), &target) != 0) return t;  // fresh
  t.is_directory = S_ISDIR(target.st_mode);
  if (!S_ISREG(target.st_mode)) {
    t.kind = OutputTarget::special;
    return t;
  }
  t.kind = OutputTarget::regular;
  if (S_ISLNK(link.st_mode)) {  // replace the link's target, keep the link
    std::error_code ec;
    fs::path real = fs::canonical(path, ec);
    if (!ec) t.path = real.string();
  }
  return t;
}

bool write_output(const std::string& text, const std::string& path, Session& session) {
  OutputTarget t = output_target(path);
  if (t.is_directory) {
    report(session, path, "it is a directory");
    return false;
  }
  if (t.kind == OutputTarget::descriptor) {
    std::fflush(stdout);
    bool ok = write_fd(t.fd, text);
    if (!ok) report(session, t.fd == 1 ? "<stdout>" : path, std::strerror(errno));
    return ok;
  }
  if (t.kind == OutputTarget::special) return write_through(text, t.path, session);
  return write_replacing(text, t.path, session);
}

void remove_stale_temporaries(const std::string& path) {
  fs::path p(path);
  fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  std::string prefix = p.filename().string() + ".tmp-";
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    int pid = pid_of_temporary(it->path().filename().string(), prefix);
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;  // still running (or not ours to tell)
    std::error_code ignored;
    fs::remove(it->path(), ignored);
  }
}

}  // namespace sinew::cli
