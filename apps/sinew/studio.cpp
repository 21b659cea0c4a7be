// `sinew studio [FILE ...] [--port N] [--no-open]`: the studio's local server (studio/,
// docs/studio.md). Prints its URL with the token, serves until SIGINT or SIGTERM. Built into
// `sinew-studio` (studio_main.cpp), which `sinew studio` becomes (studio_exec.cpp).
#include "studio/studio.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

#include "apps/sinew/commands.hpp"
#include "support/resources.hpp"

extern char** environ;

namespace sinew::cli {
namespace {

support::Code load_code(support::LoadError error) {
  switch (error) {
    case support::LoadError::not_found:
      return support::Code::file_not_found;
    case support::LoadError::is_directory:
      return support::Code::file_is_directory;
    case support::LoadError::too_large:
      return support::Code::file_too_large;
    default:
      return support::Code::file_unreadable;
  }
}

// Each file must be a readable regular file now: the studio refuses every other path later.
bool files_ok(const StudioArgs& args, Session& session) {
  bool ok = true;
  for (const auto& file : args.files) {
    support::LoadError error = support::LoadError::none;
    if (session.sources().load(file, &error).valid() && error == support::LoadError::none) continue;
    session.diags().emit_global(load_code(error), "cannot open `" + file + "` for the studio");
    ok = false;
  }
  return ok;
}

// A browser for the URL, when the desktop has one (xdg-open); nothing when it has not.
void open_browser(const std::string& url) {
  pid_t pid = 0;
  const char* argv[] = {"xdg-open", url.c_str(), nullptr};
  if (posix_spawnp(&pid, "xdg-open", nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
    std::fprintf(stderr, "sinew studio: no browser opened (xdg-open not found); open the URL\n");
}

// SIGINT and SIGTERM write a byte to a pipe; one thread reads it and stops the server (stop()
// is not async-signal-safe, write(2) is). A handler rather than sigwait: threads started
// before main (a library's pool) would not have the signals blocked.
int g_stop_pipe[2] = {-1, -1};

extern "C" void on_stop_signal(int) {
  const char byte = 1;
  [[maybe_unused]] ssize_t n = write(g_stop_pipe[1], &byte, 1);
}

void install_stop_handlers() {
  if (pipe(g_stop_pipe) != 0) return;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);  // also when the shell started us with SIGINT ignored
  sigaction(SIGTERM, &action, nullptr);
}

void port_in_use(int port, Session& session) {
  session.diags()
      .emit_global(support::Code::studio_port_unavailable,
                   fmt::format("cannot listen on 127.0.0.1:{}: {}", port,
                               errno ? std::strerror(errno) : "the port is in use"))
      .note("another program (perhaps another `sinew studio`) holds this port")
      .help("choose another with --port N, or --port 0 for any free port");
}

int serve(const StudioArgs& args, Session& session) {
  studio::Config config;
  config.files = args.files;
  config.web_dir = support::resource_dir(support::Resource::web);
  studio::Server server(config);
  errno = 0;
  if (server.bind(args.port) < 0) {
    port_in_use(args.port, session);
    return kUsage;
  }
  if (config.web_dir.empty())
    std::fprintf(stderr, "sinew studio: the page was not built (no node/npm); API only\n");
  std::printf("sinew studio: %s\n", server.url().c_str());
  std::fflush(stdout);
  if (!args.no_open) open_browser(server.url());
  std::thread waiter([&server] {
    char byte = 0;
    while (read(g_stop_pipe[0], &byte, 1) < 0 && errno == EINTR) {
    }
    server.stop();
  });
  const bool listened = server.run();
  on_stop_signal(0);  // a stop that did not come from a signal ends the waiter too
  waiter.join();
  std::fprintf(stderr, "sinew studio: stopped\n");
  return listened ? kOk : kUsage;
}

}  // namespace

int run_studio(const StudioArgs& args) {
  Session session;
  install_stop_handlers();
  int code = files_ok(args, session) ? serve(args, session) : kUsage;
  session.render(CommonOptions{});
  if (session.exit_code() != kOk) return session.exit_code();
  return code;
}

}  // namespace sinew::cli
