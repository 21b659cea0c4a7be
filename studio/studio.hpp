// `sinew studio`: a local web server for the studio's page (web/) over the engine. Bound to
// 127.0.0.1 only; every request passes the Guard (Host, Origin, token) first; the API touches
// only the FileSet's files. See docs/studio.md.
#pragma once
#include <memory>
#include <string>
#include <vector>

namespace sinew::studio {

struct Config {
  std::vector<std::string> files;  ///< the models given on the command line
  std::string web_dir;             ///< the bundled page; empty: the API only (/ says why)
  std::string token;               ///< empty: a random one
};

class Server {
 public:
  explicit Server(Config config);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Binds 127.0.0.1:`port` (0: a free port the kernel picks). Returns the port, or -1 when
  /// it cannot be bound (another program holds it).
  int bind(int port);
  /// http://127.0.0.1:PORT/?token=TOKEN, once bound.
  std::string url() const;
  /// Serves until stop() (from another thread); false when it could not listen.
  bool run();
  void stop();

  struct Impl;  ///< opaque: httplib stays out of this header

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace sinew::studio
