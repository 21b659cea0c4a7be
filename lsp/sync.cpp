// Document sync (didOpen / didChange / didClose) and publishDiagnostics.
#include <algorithm>
#include <map>

#include "lsp/positions.hpp"
#include "lsp/server.hpp"

namespace sinew::lsp {
namespace {

int severity(support::Severity s) {
  switch (s) {
    case support::Severity::error:
      return 1;
    case support::Severity::warning:
      return 2;
    case support::Severity::note:
      return 3;
    case support::Severity::help:
      return 4;
  }
  return 1;
}

// An incremental change (a client may send one although the server asks for full text).
void apply_change(std::string& text, const Json& change) {
  if (!change.contains("range")) {
    text = change.at("text").get<std::string>();
    return;
  }
  const Json& r = change["range"];
  auto pos = [&](const Json& p) {
    return offset_of(text, {p.at("line").get<uint32_t>(), p.at("character").get<uint32_t>()});
  };
  uint32_t b = pos(r.at("start")), e = pos(r.at("end"));
  if (e < b) std::swap(b, e);
  text.replace(b, e - b, change.at("text").get<std::string>());
}

}  // namespace

Json range_of(const support::SourceFile& file, uint32_t begin, uint32_t end) {
  Position b = position_of(file, begin), e = position_of(file, end < begin ? begin : end);
  return {{"start", {{"line", b.line}, {"character", b.character}}},
          {"end", {{"line", e.line}, {"character", e.character}}}};
}

std::string Server::key_of(const std::string& uri) {
  return engine::DocumentStore::key(path_for_uri(uri));
}

std::string Server::uri_of_key(const std::string& key) const {
  auto it = uris_.find(key);
  return it != uris_.end() && !it->second.empty() ? it->second.back() : uri_of_path(key);
}

std::string Server::uri_of(support::FileId file, const support::SourceManager& sm) const {
  return uri_of_key(engine::DocumentStore::key(sm.file(file).path()));
}

Json Server::location(support::Span span, const support::SourceManager& sm) const {
  return {{"uri", uri_of(span.file, sm)},
          {"range", range_of(sm.file(span.file), span.begin, span.end)}};
}

void Server::did_open(const Json& params) {
  const Json& doc = params.at("textDocument");
  const std::string uri = doc.at("uri");
  const std::string key = key_of(uri);
  store_.open(key, doc.at("text").get<std::string>(), doc.value("version", int64_t{0}));
  auto& uris = uris_[key];
  std::erase(uris, uri);
  uris.push_back(uri);
  unchecked_.erase(key);
  check(key);
}

void Server::did_change(const Json& params, bool check_it) {
  const Json& doc = params.at("textDocument");
  const std::string key = key_of(doc.at("uri"));
  const engine::Document* open = store_.find(key);
  if (!open) return;  // a change to a document never opened: nothing to apply it to
  std::string text = open->text;
  for (const auto& change : params.at("contentChanges")) apply_change(text, change);
  store_.change(open->path, std::move(text), doc.value("version", open->version + 1));
  if (!check_it) {
    unchecked_.insert(key);
    return;
  }
  unchecked_.erase(key);
  check(key);
}

void Server::check_unchecked() {
  while (!unchecked_.empty()) {
    const std::string key = *unchecked_.begin();
    unchecked_.erase(unchecked_.begin());
    if (store_.find(key)) check(key);
  }
}

void Server::change_unchecked(const Json& msg) {
  try {
    if (initialized_ && !shutdown_) did_change(member(msg, "params"), false);
  } catch (const std::exception&) {
    // as any notification: a malformed one is dropped
  }
}

void Server::did_close(const Json& params) {
  const std::string uri = params.at("textDocument").at("uri");
  const std::string key = key_of(uri);
  auto& uris = uris_[key];
  std::erase(uris, uri);
  auto it = analyses_.find(key);
  std::vector<std::string> cleared{uri};  // what the client shows under this URI goes
  if (uris.empty()) {
    uris_.erase(key);
    store_.close(key);
    unchecked_.erase(key);
    if (it != analyses_.end()) cleared = it->second.published;  // and all this document showed
    if (it != analyses_.end()) analyses_.erase(it);
    if (std::find(cleared.begin(), cleared.end(), uri) == cleared.end()) cleared.push_back(uri);
  } else if (it != analyses_.end()) {
    std::erase(it->second.published, uri);
  }
  for (const auto& target : cleared)
    send({{"jsonrpc", "2.0"},
          {"method", "textDocument/publishDiagnostics"},
          {"params", {{"uri", target}, {"diagnostics", Json::array()}}}});
}

void Server::check(const std::string& key) {
  check_one(key);
  // Other open documents that import this one (as their last check read them) see its new text.
  std::vector<std::string> importers;
  for (auto& [other, a] : analyses_) {
    if (other == key) continue;
    const auto& files = index(a).files();
    const auto& sm = a.checked.session->sources();
    for (size_t i = 1; i < files.size(); ++i)
      if (engine::DocumentStore::key(sm.file(files[i].file).path()) == key)
        importers.push_back(other);
  }
  for (const auto& other : importers) check_one(other);
}

void Server::check_one(const std::string& key) {
  Analysis fresh;
  fresh.checked = engine::check_document(store_, key, {}, overrides_);
  if (solve_) engine::solve_document(fresh.checked, solver_);
  auto it = analyses_.find(key);
  if (it != analyses_.end()) fresh.published = std::move(it->second.published);
  Analysis& a = analyses_[key] = std::move(fresh);
  publish(a, key);
}

Json Server::diagnostic(const support::Diagnostic& d, const support::SourceManager& sm) const {
  Json out = {{"severity", severity(d.severity)},
              {"code", std::string(support::code_info(d.code).code)},
              {"source", "sinew"}};
  std::string message = d.message;
  Json related = Json::array();
  for (size_t i = 1; i < d.labels.size(); ++i)
    if (!d.labels[i].text.empty() && d.labels[i].span.valid())
      related.push_back(
          {{"location", location(d.labels[i].span, sm)}, {"message", d.labels[i].text}});
  for (const auto& c : d.children) {
    std::string line = std::string(support::severity_name(c.level)) + ": " + c.message;
    if (c.span && c.span->valid())
      related.push_back({{"location", location(*c.span, sm)}, {"message", line}});
    else
      message += "\n" + line;  // no place to point at: part of the message
  }
  out["message"] = message;
  if (!related.empty()) out["relatedInformation"] = related;
  const support::Label* primary = d.primary();
  if (primary && primary->span.valid())
    out["range"] = range_of(sm.file(primary->span.file), primary->span.begin, primary->span.end);
  else  // a diagnostic of no place (a missing file): the document's start
    out["range"] = {{"start", {{"line", 0}, {"character", 0}}},
                    {"end", {{"line", 0}, {"character", 0}}}};
  return out;
}

void Server::publish(Analysis& a, const std::string& key) {
  const support::SourceManager& sm = a.checked.session->sources();
  const std::string uri = uri_of_key(key);  // the document's diagnostics gather here
  std::map<std::string, Json> by_uri{{uri, Json::array()}};
  for (const auto& target : a.published) by_uri.emplace(target, Json::array());  // to clear
  for (const auto& d : a.checked.diagnostics) {
    const support::Label* primary = d.primary();
    const bool placed = primary && primary->span.valid();
    if (placed && sm.file(primary->span.file).path() == "<command line>") {
      // A setting's mistake (an unknown `set` name): on the document, naming the setting.
      Json shown = diagnostic(d, sm);
      shown["message"] = "in the settings (`" + std::string(sm.file(primary->span.file).text()) +
                         "`): " + shown["message"].get<std::string>();
      shown["range"] = {{"start", {{"line", 0}, {"character", 0}}},
                        {"end", {{"line", 0}, {"character", 0}}}};
      by_uri[uri].push_back(std::move(shown));
      continue;
    }
    by_uri[placed ? uri_of(primary->span.file, sm) : uri].push_back(diagnostic(d, sm));
  }
  if (auto open = uris_.find(key); open != uris_.end())  // each URI the client opened it under
    for (const auto& other : open->second) by_uri[other] = by_uri[uri];
  const engine::Document* doc = store_.find(key);
  a.published.clear();
  for (auto& [target, list] : by_uri) {
    if (!list.empty()) a.published.push_back(target);
    Json params = {{"uri", target}, {"diagnostics", std::move(list)}};
    if (doc && key_of(target) == key) params["version"] = doc->version;
    send({{"jsonrpc", "2.0"}, {"method", "textDocument/publishDiagnostics"}, {"params", params}});
  }
}

}  // namespace sinew::lsp
