#include "studio/guard.hpp"

#include <array>
#include <fstream>
#include <stdexcept>

namespace sinew::studio {
namespace {

// Compares without stopping at the first difference, so timing says nothing of the token.
bool same_secret(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned diff = 0;
  for (size_t i = 0; i < a.size(); ++i)
    diff |=
        static_cast<unsigned>(static_cast<unsigned char>(a[i]) ^ static_cast<unsigned char>(b[i]));
  return diff == 0;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

}  // namespace

bool Guard::host_ok(std::string_view host) const {
  const std::string port = ":" + std::to_string(port_);
  return host == "127.0.0.1" + port || host == "localhost" + port;
}

bool Guard::origin_ok(std::string_view origin) const {
  if (origin.empty()) return true;  // same-origin GETs and non-browser clients send none
  const std::string port = ":" + std::to_string(port_);
  return origin == "http://127.0.0.1" + port || origin == "http://localhost" + port;
}

bool Guard::token_ok(std::string_view candidate) const {
  return !candidate.empty() && same_secret(candidate, token_);
}

std::string_view Guard::cookie_token(std::string_view cookie) const {
  const std::string name = cookie_name();
  while (!cookie.empty()) {
    const size_t semi = cookie.find(';');
    std::string_view pair = trim(cookie.substr(0, semi));
    const size_t eq = pair.find('=');
    if (eq != std::string_view::npos && pair.substr(0, eq) == name) return pair.substr(eq + 1);
    cookie = semi == std::string_view::npos ? std::string_view() : cookie.substr(semi + 1);
  }
  return {};
}

Verdict Guard::judge(const RequestFacts& r) const {
  if (!host_ok(r.host)) return Verdict::bad_host;
  if (!origin_ok(r.origin)) return Verdict::bad_origin;
  if (token_ok(r.header_token) || token_ok(cookie_token(r.cookie))) return Verdict::ok;
  if (token_ok(r.query_token)) return Verdict::ok_by_query;
  return Verdict::no_token;
}

std::string Guard::cookie_name() const { return "sinew_studio_" + std::to_string(port_); }

std::string Guard::set_cookie() const {
  return cookie_name() + "=" + token_ + "; Path=/; HttpOnly; SameSite=Strict";
}

std::string random_token() {
  std::array<unsigned char, 16> bytes{};
  std::ifstream in("/dev/urandom", std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), bytes.size()))
    throw std::runtime_error("cannot read /dev/urandom for the studio's token");
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (unsigned char b : bytes) {
    out += kHex[b >> 4];
    out += kHex[b & 15];
  }
  return out;
}

std::string_view refusal(Verdict v) {
  switch (v) {
    case Verdict::bad_host:
      return "refused: the Host header does not name this studio (127.0.0.1 or localhost)\n";
    case Verdict::bad_origin:
      return "refused: the request comes from another site's page (Origin)\n";
    case Verdict::no_token:
      return "refused: no valid token; open the URL that `sinew studio` printed\n";
    case Verdict::ok:
    case Verdict::ok_by_query:
      break;
  }
  return "";
}

}  // namespace sinew::studio
