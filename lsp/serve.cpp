// The message loop. Requests are answered one at a time, in order; what the client has sent
// already is read ahead (the bytes waiting in the pipe, never waiting for more), so that
// - a `didChange` of a document followed by another `didChange` of it, with no request
//   between them, is applied to the text without its check (the later one checks);
// - a request whose `$/cancelRequest` is already waiting is answered RequestCancelled
//   without being computed.
#include <deque>

#include "lsp/server.hpp"
#include "lsp/transport.hpp"
#include "support/json_depth.hpp"

namespace sinew::lsp {
namespace {

constexpr size_t kLookAhead = 64;  ///< messages read ahead at most

struct Pending {
  Incoming in;
  Json msg;           ///< parsed once (discarded when not JSON or not a message)
  bool deep = false;  ///< nested too deep to parse (support::json_too_deep)
};

Pending read(Reader& reader) {
  Pending p{reader.next(), Json::value_t::discarded};
  if (p.in.kind != Incoming::message) return p;
  p.deep = support::json_too_deep(p.in.body);
  if (!p.deep) p.msg = Json::parse(p.in.body, nullptr, false);
  return p;
}

std::string method_of(const Json& msg) {
  if (!msg.is_object()) return {};
  auto it = msg.find("method");
  return it != msg.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// The document a `didChange` edits; empty for any other message.
std::string changed_uri(const Json& msg) {
  if (method_of(msg) != "textDocument/didChange" || msg.contains("id")) return {};
  const Json& uri = member(member(member(msg, "params"), "textDocument"), "uri");
  return uri.is_string() ? uri.get<std::string>() : std::string();
}

// A change of `uri` that another change of it follows before any request: its check would
// be replaced before anyone could ask about it.
bool superseded(const std::string& uri, const std::deque<Pending>& ahead) {
  for (const auto& p : ahead) {
    if (p.in.kind != Incoming::message || !p.msg.is_object() || p.msg.contains("id"))
      return false;  // a request (or a broken message) may depend on this text
    if (changed_uri(p.msg) == uri) return true;
  }
  return false;
}

bool cancelled_ahead(const Json& id, const std::deque<Pending>& ahead) {
  for (const auto& p : ahead)
    if (method_of(p.msg) == "$/cancelRequest" && p.msg.contains("params") &&
        p.msg["params"].is_object() && p.msg["params"].value("id", Json()) == id)
      return true;
  return false;
}

}  // namespace

int serve(std::istream& in, std::ostream& out) {
  Server server(out);
  Reader reader(in);
  std::deque<Pending> ahead;
  for (;;) {
    if (!out) return 1;  // the client is gone (a closed pipe)
    if (ahead.empty()) ahead.push_back(read(reader));
    while (ahead.size() < kLookAhead && ahead.back().in.kind == Incoming::message &&
           in.rdbuf()->in_avail() > 0)
      ahead.push_back(read(reader));
    Pending m = std::move(ahead.front());
    ahead.pop_front();
    switch (m.in.kind) {
      case Incoming::eof:
        return server.exit_code();
      case Incoming::too_large:
        server.protocol_error(kInvalidRequest, "a message of " + std::to_string(m.in.length) +
                                                   " bytes is over the limit of " +
                                                   std::to_string(kMaxMessageBytes) +
                                                   " bytes; skipped");
        break;
      case Incoming::bad_header:
        server.protocol_error(kParseError, "unreadable message header: " + m.in.error);
        break;
      case Incoming::message: {
        if (m.deep) {
          server.refuse_too_deep();
          break;
        }
        const std::string uri = changed_uri(m.msg);
        if (!uri.empty() && superseded(uri, ahead)) {
          server.change_unchecked(m.msg);
          break;
        }
        if (m.msg.is_object() && m.msg.contains("id") && !method_of(m.msg).empty() &&
            cancelled_ahead(m.msg["id"], ahead)) {
          server.cancelled(m.msg["id"]);
          break;
        }
        if (!server.handle(std::move(m.msg))) return server.exit_code();
        break;
      }
    }
  }
}

}  // namespace sinew::lsp
