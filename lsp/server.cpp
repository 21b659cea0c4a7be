#include "lsp/server.hpp"

#include <cmath>
#include <exception>
#include <new>
#include <tuple>

#include "engine/session.hpp"
#include "lsp/positions.hpp"
#include "lsp/transport.hpp"
#include "support/json_depth.hpp"

namespace sinew::lsp {
namespace {

Json error_response(const Json& id, int code, const std::string& message) {
  return {{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}};
}

bool valid_id(const Json& id) { return id.is_number_integer() || id.is_string(); }

}  // namespace

std::string path_for_uri(const std::string& uri) {
  std::string path = path_of_uri(uri);
  return path.empty() ? uri : path;
}

void Server::send(const Json& msg) {
  // Our strings may quote invalid UTF-8 from a model: replaced, never an exception.
  write_message(out_, msg.dump(-1, ' ', false, Json::error_handler_t::replace));
}

void Server::protocol_error(int code, const std::string& message) {
  send(error_response(nullptr, code, message));
}

bool Server::handle(const std::string& body) {
  if (support::json_too_deep(body)) {
    refuse_too_deep();
    return true;
  }
  return handle(Json::parse(body, nullptr, false));
}

void Server::refuse_too_deep() {
  protocol_error(kParseError, "the message nests arrays and objects more than " +
                                  std::to_string(support::kMaxJsonDepth) + " levels deep");
}

const Json& member(const Json& msg, const char* key) {
  static const Json empty = Json::object();
  if (!msg.is_object()) return empty;
  auto it = msg.find(key);
  return it != msg.end() ? *it : empty;
}

void Server::cancelled(const Json& id) {
  send(error_response(id, kRequestCancelled, "cancelled by the client before it was computed"));
}

bool Server::handle(Json msg) {
  if (msg.is_discarded()) {
    protocol_error(kParseError, "the message is not JSON");
    return true;
  }
  if (!msg.is_object()) {
    protocol_error(kInvalidRequest, "a message is a JSON object (batches are not used by LSP)");
    return true;
  }
  auto method = msg.find("method");
  if (method == msg.end()) return true;  // a response: the server sends no requests
  if (!method->is_string()) {
    send(error_response(msg.value("id", Json()), kInvalidRequest, "`method` is not a string"));
    return true;
  }
  if (*method == "exit") return false;
  dispatch(msg);
  check_unchecked();  // a change whose checking change was malformed: its text is checked now
  return true;
}

void Server::dispatch(const Json& msg) {
  const std::string method = msg["method"];
  const Json& params = member(msg, "params");  // a reference: a copy recurses per level
  const bool is_request = msg.contains("id");
  if (!is_request) {
    try {
      if (initialized_ && !shutdown_) notification(method, params);
    } catch (const std::exception&) {
      // A notification has no answer: a malformed one is dropped.
    }
    return;
  }
  const Json& id = msg["id"];
  if (!valid_id(id)) {
    send(error_response(nullptr, kInvalidRequest, "`id` is neither a number nor a string"));
    return;
  }
  try {
    if (!initialized_ && method != "initialize")
      throw RpcError{kServerNotInitialized, "the server is not initialized"};
    if (shutdown_) throw RpcError{kInvalidRequest, "the server is shut down"};
    send({{"jsonrpc", "2.0"}, {"id", id}, {"result", request(method, params)}});
  } catch (const RpcError& e) {
    send(error_response(id, e.code, e.message));
  } catch (const Json::exception& e) {
    send(error_response(id, kInvalidParams, std::string("invalid params: ") + e.what()));
  } catch (const std::bad_alloc&) {
    send(error_response(id, kInternalError, "out of memory"));
  } catch (const std::exception& e) {
    send(error_response(id, kInternalError, std::string("internal error: ") + e.what()));
  }
}

Json Server::request(const std::string& method, const Json& params) {
  if (method == "initialize") return initialize(params);
  if (method == "shutdown") {
    shutdown_ = true;
    return nullptr;
  }
  if (method == "textDocument/hover") return hover(params);
  if (method == "textDocument/definition") return definition(params);
  if (method == "textDocument/references") return references(params);
  if (method == "textDocument/documentSymbol") return document_symbol(params);
  if (method == "textDocument/completion") return completion(params);
  if (method == "textDocument/rename") return rename(params);
  if (method == "textDocument/formatting") return formatting(params);
  if (method == "textDocument/rangeFormatting") return range_formatting(params);
  if (method == "textDocument/codeAction") return code_action(params);
  if (method == "workspace/symbol") return workspace_symbol(params);
  if (method == "textDocument/signatureHelp") return signature_help(params);
  throw RpcError{kMethodNotFound, "unknown method `" + method + "`"};
}

void Server::notification(const std::string& method, const Json& params) {
  if (method == "textDocument/didOpen") return did_open(params);
  if (method == "textDocument/didChange") return did_change(params);
  if (method == "textDocument/didClose") return did_close(params);
  if (method == "workspace/didChangeConfiguration") return did_change_configuration(params);
  // initialized, $/cancelRequest, $/setTrace, didSave, other workspace/...: nothing to do.
}

// Options, from initializationOptions or settings.sinew (docs/lsp.md "Options"): "solve"
// adds the solve of every case (S7xxx) to each check's diagnostics; "set" and "variant"
// ({"NAME": value}) are `--set` / `--variant`; "solver" ("newton" | "relax"), "tolerance" and
// "threshold" (N) are run's. A value of the wrong kind is refused with a warning message and
// the option keeps its value; unknown keys are ignored.
void Server::set_options(const Json& options) {
  if (!options.is_object()) return;
  auto refuse = [&](const std::string& key, const std::string& want) {
    send({{"jsonrpc", "2.0"},
          {"method", "window/showMessage"},
          {"params",
           {{"type", 2},
            {"message", "sinew: option `" + key + "` must be " + want + "; ignored"}}}});
  };
  if (auto it = options.find("solve"); it != options.end()) {
    if (it->is_boolean())
      solve_ = it->get<bool>();
    else
      refuse("solve", "true or false");
  }
  for (auto [key, target] :
       {std::pair{"set", &overrides_.sets}, {"variant", &overrides_.variants}}) {
    auto it = options.find(key);
    if (it == options.end()) continue;
    if (!it->is_object()) {
      refuse(key, "an object of NAME: value");
      continue;
    }
    std::vector<std::string> texts;
    for (const auto& [name, value] : it->items()) {
      if (value.is_string())
        texts.push_back(name + "=" + value.get<std::string>());
      else if (value.is_number())
        texts.push_back(name + "=" + value.dump());  // a bare number: the param's own unit
      else
        refuse(std::string(key) + "." + name, "a string or a number");
    }
    *target = std::move(texts);
  }
  if (auto it = options.find("solver"); it != options.end()) {
    if (it->is_string() && (*it == "newton" || *it == "relax"))
      solver_.solver = *it == "newton" ? runtime::SolverKind::newton : runtime::SolverKind::relax;
    else
      refuse("solver", "\"newton\" or \"relax\"");
  }
  for (auto [key, target] :
       {std::pair{"tolerance", &solver_.tolerance}, {"threshold", &solver_.threshold}}) {
    auto it = options.find(key);
    if (it == options.end()) continue;
    if (it->is_number() && std::isfinite(it->get<double>()) && it->get<double>() > 0)
      *target = it->get<double>();
    else
      refuse(key, "a positive number of newtons");
  }
}

void Server::did_change_configuration(const Json& params) {
  const Json settings = params.value("settings", Json::object());
  if (!settings.is_object()) return;
  const auto before = std::tuple(solve_, overrides_.sets, overrides_.variants, solver_.solver,
                                 solver_.tolerance, solver_.threshold);
  set_options(settings.value("sinew", Json::object()));
  if (before == std::tuple(solve_, overrides_.sets, overrides_.variants, solver_.solver,
                           solver_.tolerance, solver_.threshold))
    return;
  std::vector<std::string> open;
  for (const auto& [key, a] : analyses_) open.push_back(key);
  for (const auto& key : open) check_one(key);
}

Json Server::initialize(const Json& params) {
  if (initialized_) throw RpcError{kInvalidRequest, "`initialize` was already received"};
  initialized_ = true;
  set_options(params.value("initializationOptions", Json::object()));
  Json caps = {
      {"positionEncoding", "utf-16"},
      {"textDocumentSync", {{"openClose", true}, {"change", 1}}},  // full text
      {"hoverProvider", true},
      {"definitionProvider", true},
      {"referencesProvider", true},
      {"documentSymbolProvider", true},
      {"renameProvider", true},
      {"documentFormattingProvider", true},
      {"documentRangeFormattingProvider", true},
      {"codeActionProvider", {{"codeActionKinds", {"quickfix"}}}},
      {"workspaceSymbolProvider", true},
      {"signatureHelpProvider", {{"triggerCharacters", {" "}}}},
      {"completionProvider", {{"triggerCharacters", {"/", "."}}}},
  };
  return {{"capabilities", caps},
          {"serverInfo", {{"name", "sinew"}, {"version", std::string(engine::version())}}}};
}

}  // namespace sinew::lsp
