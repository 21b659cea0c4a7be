#include "cli/batch_output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sinew::cli::batch {
namespace {

void unwritable(Session& s, const std::string& path, const std::string& why) {
  s.diags().emit_global(support::Code::output_unwritable,
                        fmt::format("cannot write `{}`: {}", path, why));
}

bool write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    text.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

}  // namespace

TableWriter::~TableWriter() {
  if (fd_ > 1) ::close(fd_);
}

bool TableWriter::resume_from(const std::string& text, std::set<size_t>& done, size_t& done_failed,
                              Session& s) {
  std::string why;
  auto table = read_table(text, why);
  auto mismatch = [&](const std::string& reason) {
    s.diags()
        .emit_global(support::Code::resume_mismatch,
                     fmt::format("cannot resume `{}`: {}", path_, reason))
        .help(
            "give the same files, params, variants, cases, solver, format and shard as the "
            "batch that wrote it, or another -o");
    return false;
  };
  if (!table) return mismatch(why);
  if (table->format != format_)
    return mismatch(
        fmt::format("it is a {} table, not {}", format_name(table->format), format_name(format_)));
  if (table->plan_hash != plan_hash(plan_))
    return mismatch("it was written by a different batch plan");
  if (table->shard.index != shard_.index || table->shard.count != shard_.count)
    return mismatch(fmt::format("it holds shard {}/{}, not {}/{}", table->shard.index,
                                table->shard.count, shard_.index, shard_.count));
  for (const auto& g : table->groups) {
    done.insert(g.run);
    if (g.failed) ++done_failed;
  }
  // Drop a torn tail so that appending continues after the last whole run.
  if (::truncate(path_.c_str(), static_cast<off_t>(table->complete_bytes)) != 0) {
    unwritable(s, path_, std::strerror(errno));
    return false;
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND);
  if (fd_ < 0) unwritable(s, path_, std::strerror(errno));
  return fd_ >= 0;
}

bool TableWriter::open(const std::string& path, bool resume, std::set<size_t>& done,
                       size_t& done_failed, Session& s) {
  path_ = path;
  if (path.empty() || path == "-") {
    if (resume) {
      s.diags()
          .emit_global(support::Code::bad_option_value,
                       "`--resume` needs the table's file, `-o FILE`")
          .note("a table written to stdout cannot be read back");
      return false;
    }
    fd_ = 1;
    return append(header_text(plan_, format_, shard_), s);
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    unwritable(s, path, "it is a directory");
    return false;
  }
  if (resume && std::filesystem::exists(path, ec)) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in.bad() && !text.str().empty()) return resume_from(text.str(), done, done_failed, s);
  }
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd_ < 0) {
    unwritable(s, path, std::strerror(errno));
    return false;
  }
  return append(header_text(plan_, format_, shard_), s);
}

bool TableWriter::append(const std::string& text, Session& s) {
  if (fd_ < 0) return false;
  if (write_all(fd_, text)) return true;
  unwritable(s, fd_ == 1 ? "<stdout>" : path_, std::strerror(errno));
  return false;
}

bool TableWriter::close(Session& s) {
  if (fd_ <= 1) return true;
  int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) unwritable(s, path_, std::strerror(errno));
  return rc == 0;
}

}  // namespace sinew::cli::batch
