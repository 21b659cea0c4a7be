// hover, definition, references, documentSymbol, rename: from the document's index.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>

#include "frontend/compile.hpp"
#include "lsp/format_range.hpp"
#include "lsp/positions.hpp"
#include "lsp/server.hpp"

namespace sinew::lsp {
namespace {

using engine::NameDef;
using engine::NameKind;

// LSP's SymbolKind numbers.
int symbol_kind(NameKind k) {
  switch (k) {
    case NameKind::node:
      return 19;  // Object
    case NameKind::element:
      return 8;  // Field
    case NameKind::surface:
      return 11;  // Interface
    case NameKind::let:
      return 13;  // Variable
    case NameKind::param:
      return 14;  // Constant
    case NameKind::variant:
      return 10;  // Enum
    case NameKind::submodel:
      return 5;  // Class
    case NameKind::port:
      return 26;  // TypeParameter
    case NameKind::parameter:
      return 7;  // Property
    case NameKind::instance:
      return 23;  // Struct
    case NameKind::mirror:
      return 23;  // Struct
    case NameKind::case_block:
      return 24;  // Event
    case NameKind::loop_variable:
      return 3;  // Namespace
  }
  return 13;
}

}  // namespace

Server::Analysis& Server::analysis(const Json& params) {
  const std::string uri = params.at("textDocument").at("uri");
  auto it = analyses_.find(key_of(uri));
  if (it == analyses_.end()) throw RpcError{kInvalidParams, "`" + uri + "` is not open"};
  return it->second;
}

engine::DocumentIndex& Server::index(Analysis& a) {
  if (!a.index) a.index = std::make_unique<engine::DocumentIndex>(a.checked);
  return *a.index;
}

// What the identifier [id.first, id.second) of the document names, by its scopes; where the
// resolver knows no use there (a name in a statement that did not parse), every definition of
// the spelling, as before scopes.
std::vector<const NameDef*> Server::defs_here(Analysis& a, std::pair<uint32_t, uint32_t> id) {
  auto defs = index(a).defs_at(a.checked.file, id.first);
  if (!defs.empty()) return defs;
  std::string_view text = a.checked.session->sources().file(a.checked.file).text();
  return index(a).find(text.substr(id.first, id.second - id.first));
}

uint32_t Server::offset(Analysis& a, const Json& params) {
  const Json& p = params.at("position");
  if (!a.checked.file.valid()) return 0;
  std::string_view text = a.checked.session->sources().file(a.checked.file).text();
  return offset_of(text, {p.at("line").get<uint32_t>(), p.at("character").get<uint32_t>()});
}

Json Server::hover(const Json& params) {
  Analysis& a = analysis(params);
  if (!a.checked.file.valid()) return nullptr;
  const auto& file = a.checked.session->sources().file(a.checked.file);
  auto id = engine::identifier_at(file.text(), offset(a, params));
  if (!id) return nullptr;
  auto defs = defs_here(a, *id);
  if (defs.empty()) return nullptr;
  std::string written = engine::written_name_at(file.text(), id->first, id->second);
  std::string text;
  for (size_t i = 0; i < defs.size() && i < 3; ++i)
    text += (i ? "\n\n---\n\n" : "") + index(a).describe(*defs[i], written);
  return {{"contents", {{"kind", "markdown"}, {"value", text}}},
          {"range", range_of(file, id->first, id->second)}};
}

namespace {

// The file of the `import "file"` / `import module` statement on the line of `at`, if any.
std::optional<std::string> import_at(std::string_view text, uint32_t at, const std::string& path) {
  size_t start = at == 0 ? 0 : text.rfind('\n', at - 1);
  start = start == std::string_view::npos || at == 0 ? 0 : start + 1;
  std::string_view line = text.substr(start, text.find('\n', start) - start);
  const size_t lead = line.find_first_not_of(" \t");
  if (lead == std::string_view::npos || line.substr(lead, 7) != "import ") return std::nullopt;
  std::string_view what = line.substr(lead + 7);
  what = what.substr(std::min(what.find_first_not_of(" \t"), what.size()));
  const bool quoted = !what.empty() && what[0] == '"';
  size_t end = quoted ? what.find('"', 1) : what.find_first_of(" \t%;\r");
  if (quoted && end == std::string_view::npos) return std::nullopt;
  std::string name(quoted ? what.substr(1, end - 1) : what.substr(0, end));
  return frontend::resolve_import(quoted, name, path);
}

}  // namespace

Json Server::definition(const Json& params) {
  Analysis& a = analysis(params);
  Json out = Json::array();
  if (!a.checked.file.valid()) return out;
  const auto& sm = a.checked.session->sources();
  std::string_view text = sm.file(a.checked.file).text();
  const uint32_t at = offset(a, params);
  if (auto file = import_at(text, at, sm.file(a.checked.file).path())) {
    return Json::array({{{"uri", uri_of_key(engine::DocumentStore::key(*file))},
                         {"range",
                          {{"start", {{"line", 0}, {"character", 0}}},
                           {"end", {{"line", 0}, {"character", 0}}}}}}});
  }
  auto id = engine::identifier_at(text, at);
  if (!id) return out;
  for (const NameDef* d : defs_here(a, *id)) out.push_back(location(d->name_span, sm));
  return out;
}

Json Server::references(const Json& params) {
  Analysis& a = analysis(params);
  Json out = Json::array();
  if (!a.checked.file.valid()) return out;
  const auto& sm = a.checked.session->sources();
  std::string_view text = sm.file(a.checked.file).text();
  auto id = engine::identifier_at(text, offset(a, params));
  if (!id) return out;
  std::string_view name = text.substr(id->first, id->second - id->first);
  const bool declarations =
      params.value("context", Json::object()).value("includeDeclaration", true);
  const auto defs = defs_here(a, *id);
  std::set<std::pair<int32_t, uint32_t>> defined, seen;
  std::vector<support::Span> spans;
  for (const NameDef* d : defs) {
    defined.insert({d->name_span.file.value, d->name_span.begin});
    for (const auto& s : index(a).references(*d)) spans.push_back(s);
  }
  // A name no scope defines (a variant's choice) keeps the lexical scan's occurrences.
  if (defs.empty() && index(a).find(name).empty()) spans = index(a).occurrences(name);
  for (const auto& span : spans)
    if ((declarations || !defined.count({span.file.value, span.begin})) &&
        seen.insert({span.file.value, span.begin}).second)
      out.push_back(location(span, sm));
  return out;
}

namespace {

Json symbols(const std::vector<NameDef>& defs, const support::SourceFile& file) {
  Json out = Json::array();
  for (const auto& d : defs) {
    if (d.kind == NameKind::loop_variable && d.children.empty()) continue;
    Json s = {{"name", d.kind == NameKind::loop_variable ? "for " + d.name : d.written},
              {"detail", d.head.empty() ? std::string(engine::to_string(d.kind)) : d.head},
              {"kind", symbol_kind(d.kind)},
              {"range", range_of(file, d.full_span.begin, d.full_span.end)},
              {"selectionRange", range_of(file, d.name_span.begin, d.name_span.end)}};
    if (!d.children.empty()) s["children"] = symbols(d.children, file);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

Json Server::document_symbol(const Json& params) {
  Analysis& a = analysis(params);
  if (!a.checked.file.valid() || index(a).files().empty()) return Json::array();
  const auto& file = a.checked.session->sources().file(a.checked.file);
  return symbols(index(a).files()[0].defs, file);
}

Json Server::workspace_symbol(const Json& params) {
  std::string query = params.value("query", "");
  for (char& c : query) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  Json out = Json::array();
  std::set<std::pair<std::string, uint32_t>> seen;  // a file imported by two documents: once
  for (auto& [uri, a] : analyses_) {
    const auto& sm = a.checked.session->sources();
    for (const NameDef* d : index(a).all()) {
      std::string name = d->written;
      for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (name.find(query) == std::string::npos) continue;
      if (!seen.insert({sm.file(d->name_span.file).path(), d->name_span.begin}).second) continue;
      out.push_back({{"name", d->written},
                     {"kind", symbol_kind(d->kind)},
                     {"location", location(d->name_span, sm)}});
    }
  }
  return out;
}

// The machine-applicable fixes (did-you-mean, `let` -> `param`) of the diagnostics whose fix
// touches the requested range, each a quick fix that edits this document.
Json Server::code_action(const Json& params) {
  Analysis& a = analysis(params);
  Json out = Json::array();
  if (!a.checked.file.valid()) return out;
  const auto& file = a.checked.session->sources().file(a.checked.file);
  const Json& range = params.at("range");
  const auto at = [&](const Json& p) {
    return offset_of(file.text(),
                     {p.at("line").get<uint32_t>(), p.at("character").get<uint32_t>()});
  };
  const uint32_t from = at(range.at("start")), to = at(range.at("end"));
  const std::string uri = params.at("textDocument").at("uri");
  for (const auto& d : a.checked.diagnostics)
    for (const auto& f : d.fixes) {
      if (f.span.file != a.checked.file || f.span.end < from || f.span.begin > to) continue;
      Json edit = {{"range", range_of(file, f.span.begin, f.span.end)}, {"newText", f.replacement}};
      out.push_back({{"title", f.message},
                     {"kind", "quickfix"},
                     {"isPreferred", d.fixes.size() == 1},
                     {"edit", {{"changes", {{uri, Json::array({edit})}}}}}});
    }
  return out;
}

// `sinew fmt`'s layout of the buffer as one edit of the whole text; none when it is laid out
// already or does not parse (the syntax errors are in its diagnostics).
Json Server::formatting(const Json& params) {
  Analysis& a = analysis(params);
  if (!a.checked.file.valid()) return Json::array();
  const auto& file = a.checked.session->sources().file(a.checked.file);
  std::optional<std::string> layout = laid_out(file);
  if (!layout || *layout == file.text()) return Json::array();
  const auto size = static_cast<uint32_t>(file.text().size());
  return Json::array({{{"range", range_of(file, 0, size)}, {"newText", *layout}}});
}

}  // namespace sinew::lsp
