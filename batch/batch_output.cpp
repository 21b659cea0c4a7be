#include "batch/batch_output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace sinew::cli::batch {
namespace {

void unwritable(Session& s, const std::string& path, const std::string& why) {
  s.diags().emit_global(support::Code::output_unwritable,
                        fmt::format("cannot write `{}`: {}", path, why));
}

// The whole file behind `fd`, from offset 0; false on a read error.
bool read_all(int fd, std::string& text) {
  char buf[1 << 16];
  for (off_t at = 0;;) {
    ssize_t n = ::pread(fd, buf, sizeof buf, at);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) return true;
    text.append(buf, static_cast<size_t>(n));
    at += n;
  }
}

}  // namespace

TableWriter::~TableWriter() {
  if (owned_ && fd_ >= 0) ::close(fd_);  // also releases the lock
}

bool TableWriter::resume_from(const std::string& text, Resumed& resumed, Session& s) {
  std::string why;
  auto table = read_table(text, why);
  auto mismatch = [&](const std::string& reason) {
    s.diags()
        .emit_global(support::Code::resume_mismatch,
                     fmt::format("cannot resume `{}`: {}", path_, reason))
        .help(
            "give the same files (unchanged), params, variants, cases, solver, format and shard "
            "as the batch that wrote it, or another -o");
    return false;
  };
  if (!table) return mismatch(why);
  if (table->format != format_)
    return mismatch(
        fmt::format("it is a {} table, not {}", format_name(table->format), format_name(format_)));
  if (table->plan_hash != plan_hash(plan_)) return mismatch(plan_difference(table->plan, plan_));
  if (table->shard.index != shard_.index || table->shard.count != shard_.count)
    return mismatch(fmt::format("it holds shard {}/{}, not {}/{}", table->shard.index,
                                table->shard.count, shard_.index, shard_.count));
  resumed.done.assign(plan_.total(), false);
  for (const auto& g : table->groups) {
    if (g.run < resumed.done.size()) resumed.done[g.run] = true;
    ++resumed.runs;
    if (g.failed) ++resumed.failed;
  }
  resumed.dropped = table->dropped;
  // Drop a cut last run so that appending continues after the last whole one.
  end_ = static_cast<off_t>(table->complete_bytes);
  if (::ftruncate(fd_, end_) != 0 || ::lseek(fd_, end_, SEEK_SET) < 0) {
    unwritable(s, path_, std::strerror(errno));
    return false;
  }
  return true;
}

bool TableWriter::lock(Session& s) {
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return true;
  if (errno == EWOULDBLOCK) {
    s.diags()
        .emit_global(support::Code::output_unwritable,
                     fmt::format("cannot write `{}`: another sinew batch is writing it", path_))
        .note("the table was left as it is")
        .help(
            "wait for that batch (or stop it), or give this one another -o; the shards of one "
            "batch each need their own table, joined with `sinew merge`");
  } else {
    unwritable(s, path_, fmt::format("cannot lock it: {}", std::strerror(errno)));
  }
  return false;
}

bool TableWriter::open_regular(const std::string& path, bool resume, Resumed& resumed, Session& s) {
  // Neither O_TRUNC nor O_APPEND: the file is emptied only once it is locked, so a second
  // writer never truncates the table of the first.
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    unwritable(s, path, std::strerror(errno));
    return false;
  }
  owned_ = regular_ = true;
  if (!lock(s)) return false;
  remove_stale_temporaries(path);
  std::string text;
  if (resume && !read_all(fd_, text)) {
    unwritable(s, path, fmt::format("cannot read it back: {}", std::strerror(errno)));
    return false;
  }
  if (!text.empty()) return resume_from(text, resumed, s);
  if (::ftruncate(fd_, 0) != 0) {
    unwritable(s, path, std::strerror(errno));
    return false;
  }
  return append(header_text(plan_, format_, shard_), s);
}

bool TableWriter::open(const std::string& path, bool resume, Resumed& resumed, Session& s) {
  path_ = path;
  OutputTarget target = output_target(path);
  if (target.is_directory) {
    unwritable(s, path, "it is a directory");
    return false;
  }
  bool file = target.kind == OutputTarget::regular || target.kind == OutputTarget::fresh;
  if (resume && !file) {
    s.diags()
        .emit_global(support::Code::bad_option_value,
                     "`--resume` needs the table's file, `-o FILE`")
        .note(fmt::format("`{}` is not a regular file, so the table cannot be read back",
                          path.empty() ? "-" : path));
    return false;
  }
  if (file) return open_regular(target.path, resume, resumed, s);
  if (target.kind == OutputTarget::descriptor) {
    fd_ = target.fd;
  } else {
    fd_ = ::open(target.path.c_str(), O_WRONLY | O_CLOEXEC);  // a device or FIFO
    if (fd_ < 0) {
      unwritable(s, path, std::strerror(errno));
      return false;
    }
    owned_ = true;
  }
  return append(header_text(plan_, format_, shard_), s);
}

bool TableWriter::append(const std::string& record, Session& s) {
  if (fd_ < 0 || failed_) return false;
  if (write_fd(fd_, record)) {
    end_ += static_cast<off_t>(record.size());
    return true;
  }
  int saved = errno;
  failed_ = true;
  // Cut the partial record off, so the table still ends in a whole run.
  bool cut = regular_ && ::ftruncate(fd_, end_) == 0;
  auto d = s.diags().emit_global(
      support::Code::output_unwritable,
      fmt::format("cannot write `{}`: {}", fd_ == 1 ? "<stdout>" : path_, std::strerror(saved)));
  if (regular_)
    d.note(cut ? "the batch stopped; the table holds every run written before, each whole"
               : "the batch stopped; the last run in the table may be cut short")
        .help("make room (or raise the limit) and run the same batch again with --resume");
  else
    d.note("the batch stopped");
  return false;
}

bool TableWriter::close(Session& s) {
  if (!owned_ || fd_ < 0) return !failed_;
  int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0 && !failed_) unwritable(s, path_, std::strerror(errno));
  return rc == 0 && !failed_;
}

}  // namespace sinew::cli::batch
