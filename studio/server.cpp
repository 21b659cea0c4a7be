#include <httplib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "studio/api.hpp"
#include "studio/guard.hpp"
#include "studio/studio.hpp"

namespace sinew::studio {
namespace fs = std::filesystem;

struct Server::Impl {
  explicit Impl(Config c) : config(std::move(c)), files(config.files), api(files) {}
  Config config;
  FileSet files;
  Api api;
  httplib::Server http;
  std::unique_ptr<Guard> guard;
  int port = -1;
};

namespace {

const char* mime_type(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  return "application/octet-stream";
}

void send(httplib::Response& res, const Reply& reply) {
  res.status = reply.status;
  res.set_content(reply.body, "application/json");
}

// The page's files: plain names inside web_dir (no `/`, no `..`: nothing else is reachable).
void serve_static(const std::string& web_dir, const std::string& name, httplib::Response& res) {
  if (web_dir.empty()) {
    res.status = 404;
    res.set_content(
        "this sinew was built without the studio's page (node and npm were not found at "
        "configure time); the JSON API under /api/ works\n",
        "text/plain");
    return;
  }
  const fs::path file = fs::path(web_dir) / name;
  std::ifstream in(file, std::ios::binary);
  if (name.find('/') != std::string::npos || name.starts_with(".") || !in) {
    res.status = 404;
    res.set_content("no such file\n", "text/plain");
    return;
  }
  std::ostringstream body;
  body << in.rdbuf();
  res.set_content(body.str(), mime_type(file));
  res.set_header("Cache-Control", "no-store");
}

httplib::Server::HandlerResponse screen(const Guard& guard, const httplib::Request& req,
                                        httplib::Response& res) {
  // The header values are held here: RequestFacts only views them.
  const std::string query = req.has_param("token") ? req.get_param_value("token") : "";
  const std::string host = req.get_header_value("Host");
  const std::string origin = req.get_header_value("Origin");
  const std::string cookie = req.get_header_value("Cookie");
  const std::string header = req.get_header_value("X-Sinew-Token");
  const RequestFacts facts{host, origin, query, cookie, header};
  const Verdict verdict = guard.judge(facts);
  if (verdict == Verdict::ok_by_query) res.set_header("Set-Cookie", guard.set_cookie());
  if (verdict == Verdict::ok || verdict == Verdict::ok_by_query) {
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_header("X-Frame-Options", "DENY");
    return httplib::Server::HandlerResponse::Unhandled;
  }
  res.status = 403;
  res.set_content(std::string(refusal(verdict)), "text/plain");
  return httplib::Server::HandlerResponse::Handled;
}

void add_routes(Server::Impl& s) {
  s.http.Get("/", [&s](const httplib::Request&, httplib::Response& res) {
    serve_static(s.config.web_dir, "index.html", res);
  });
  s.http.Get(R"(/([A-Za-z0-9_.-]+))", [&s](const httplib::Request& req, httplib::Response& res) {
    serve_static(s.config.web_dir, req.matches[1], res);
  });
  s.http.Get("/api/files", [&s](const httplib::Request&, httplib::Response& res) {
    send(res, s.api.list_files());
  });
  s.http.Get("/api/file", [&s](const httplib::Request& req, httplib::Response& res) {
    send(res, s.api.file(req.has_param("path") ? req.get_param_value("path") : ""));
  });
  s.http.Post("/api/check", [&s](const httplib::Request& req, httplib::Response& res) {
    send(res, s.api.check(req.body));
  });
  s.http.Post("/api/solve", [&s](const httplib::Request& req, httplib::Response& res) {
    send(res, s.api.solve(req.body));
  });
  s.http.Post("/api/move", [&s](const httplib::Request& req, httplib::Response& res) {
    send(res, s.api.move(req.body));
  });
  s.http.Post("/api/save", [&s](const httplib::Request& req, httplib::Response& res) {
    send(res, s.api.save(req.body));
  });
}

}  // namespace

Server::Server(Config config) : impl_(std::make_unique<Impl>(std::move(config))) {
  if (impl_->config.token.empty()) impl_->config.token = random_token();
  impl_->http.set_payload_max_length(64u << 20);  // a model of 64 MiB is already absurd
  // httplib's default also sets SO_REUSEPORT, which lets a second studio bind the same port
  // and share its connections; SO_REUSEADDR alone only allows a restart over TIME_WAIT.
  impl_->http.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  add_routes(*impl_);
}

Server::~Server() = default;

int Server::bind(int port) {
  Impl& s = *impl_;
  if (port == 0) {
    s.port = s.http.bind_to_any_port("127.0.0.1");
  } else {
    s.port = s.http.bind_to_port("127.0.0.1", port) ? port : -1;
  }
  if (s.port <= 0) return -1;
  s.guard = std::make_unique<Guard>(s.port, s.config.token);
  s.http.set_pre_routing_handler([&s](const httplib::Request& req, httplib::Response& res) {
    return screen(*s.guard, req, res);
  });
  return s.port;
}

std::string Server::url() const {
  return "http://127.0.0.1:" + std::to_string(impl_->port) + "/?token=" + impl_->config.token;
}

bool Server::run() { return impl_->port > 0 && impl_->http.listen_after_bind(); }

void Server::stop() { impl_->http.stop(); }

}  // namespace sinew::studio
