#include "cli/output.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace sinew::cli {
namespace {

bool write_all(std::FILE* f, const std::string& text) {
  return std::fwrite(text.data(), 1, text.size(), f) == text.size();
}

void report(Session& session, const std::string& path, const std::string& why) {
  session.diags()
      .emit_global(support::Code::output_unwritable,
                   fmt::format("cannot write `{}`: {}", path, why))
      .note("no result file was written");
}

}  // namespace

bool write_output(const std::string& text, const std::string& path, Session& session) {
  if (path.empty() || path == "-") {
    bool ok = write_all(stdout, text) && std::fflush(stdout) == 0;
    if (!ok) report(session, "<stdout>", std::strerror(errno));
    return ok;
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    report(session, path, "it is a directory");
    return false;
  }
  // The temporary sits beside the target so that the rename stays on one file system.
  std::string tmp = fmt::format("{}.tmp-{}", path, getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) {
    report(session, path, std::strerror(errno));
    return false;
  }
  bool ok = write_all(f, text);
  ok = (std::fclose(f) == 0) && ok;
  if (ok) fs::rename(tmp, path, ec);
  if (!ok || ec) {
    report(session, path, ec ? ec.message() : std::string(std::strerror(errno)));
    fs::remove(tmp, ec);
    return false;
  }
  return true;
}

}  // namespace sinew::cli
