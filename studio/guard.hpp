// Who may talk to the studio: the checks every request passes before any handler runs. The
// server is bound to 127.0.0.1, but a page on another site can still reach it through the
// browser (a form post, or DNS rebinding: evil.example resolved to 127.0.0.1), so a request
// must name this server in Host, come from its own page (Origin, when the browser sends one)
// and carry the token printed at start-up (in the URL once, then in the cookie it sets).
#pragma once
#include <string>
#include <string_view>

namespace sinew::studio {

enum class Verdict {
  ok,           ///< the cookie or the X-Sinew-Token header carried the token
  ok_by_query,  ///< `?token=` carried it: answer with the cookie, so later requests need no URL
  bad_host,     ///< Host is not 127.0.0.1:PORT or localhost:PORT
  bad_origin,   ///< Origin is present and not this server's
  no_token,     ///< no token, or a wrong one
};

/// What one request shows of itself (header values, empty when absent).
struct RequestFacts {
  std::string_view host;
  std::string_view origin;
  std::string_view query_token;   ///< the `token` query parameter
  std::string_view cookie;        ///< the whole Cookie header
  std::string_view header_token;  ///< X-Sinew-Token
};

class Guard {
 public:
  Guard(int port, std::string token) : port_(port), token_(std::move(token)) {}

  Verdict judge(const RequestFacts& request) const;
  /// The cookie's name: one per port, since browsers keep cookies per host, not per port.
  std::string cookie_name() const;
  /// The Set-Cookie value that lets the page's later requests in.
  std::string set_cookie() const;
  const std::string& token() const { return token_; }

 private:
  bool host_ok(std::string_view host) const;
  bool origin_ok(std::string_view origin) const;
  bool token_ok(std::string_view candidate) const;
  std::string_view cookie_token(std::string_view cookie) const;

  int port_;
  std::string token_;
};

/// 32 hex digits from /dev/urandom (128 bits).
std::string random_token();

/// The reason a refusal gives (the body of its 403).
std::string_view refusal(Verdict v);

}  // namespace sinew::studio
