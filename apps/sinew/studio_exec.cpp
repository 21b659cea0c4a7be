// `sinew studio ...` becomes `sinew-studio studio ...`, the executable beside this one: the
// studio's HTTP server (cpp-httplib, and with it OpenSSL, brotli and zlib: 7 libraries) is
// loaded by the one command that serves, not at the start of every other (docs/performance.md).
// The process is replaced (execv): its pid, signals, stdout and exit code are the server's.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/sinew/commands.hpp"

namespace sinew::cli {

int exec_studio(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path self = fs::canonical("/proc/self/exe", error);
  const std::string server = (self.parent_path() / "sinew-studio").string();
  int first = 1;  // the arguments after the `studio` sub-command's name
  while (first < argc && std::strcmp(argv[first], "studio") != 0) ++first;
  std::vector<char*> args{const_cast<char*>(server.c_str()), const_cast<char*>("studio")};
  for (int i = first + 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  if (!error) execv(server.c_str(), args.data());
  const std::string why = std::strerror(errno);
  Session session;
  session.diags()
      .emit_global(support::Code::file_not_found,
                   "cannot start the studio's server `" + server + "`: " + why)
      .note("`sinew studio` runs `sinew-studio`, installed beside `sinew`")
      .help("build the target `sinew-studio`, or install sinew again (cmake --install)");
  session.render(CommonOptions{});
  return kUsage;
}

}  // namespace sinew::cli
