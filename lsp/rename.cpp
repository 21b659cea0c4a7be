// textDocument/rename, and the checks that refuse a rename that would change the model's
// meaning (docs/lsp.md "Rename").
#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "grammar/names.hpp"
#include "lsp/positions.hpp"
#include "lsp/server.hpp"

namespace sinew::lsp {
namespace {

using Place = std::pair<std::string, uint32_t>;  ///< a file's key and a byte offset in it

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// `message` with each whole-word `from` inside backquotes (where messages quote names:
// "unknown joint `C`", "`radial.M`") replaced by `to`: a diagnostic before the rename as it
// reads after it. Prose is left alone: renaming `a` keeps "a mechanism".
std::string renamed(const std::string& message, const std::string& from, const std::string& to) {
  std::string out;
  bool quoted = false;
  for (size_t i = 0; i < message.size();) {
    if (message[i] == '`') quoted = !quoted;
    const bool starts = i == 0 || !ident_char(message[i - 1]);
    const size_t end = i + from.size();
    if (quoted && starts && message.compare(i, from.size(), from) == 0 &&
        (end == message.size() || !ident_char(message[end]))) {
      out += to;
      i = end;
    } else {
      out += message[i++];
    }
  }
  return out;
}

std::string diagnostic_key(const support::Diagnostic& d, const std::string& message) {
  return std::string(support::code_info(d.code).code) + " " + message;
}

// `text` with every edit of `edits` (LSP TextEdits of one file) applied; `begins` gets where
// each edit's new text starts in the result.
std::string apply_edits(std::string text, const Json& edits, std::vector<uint32_t>& begins) {
  struct Edit {
    uint32_t begin, end;
    std::string text;
  };
  std::vector<Edit> sorted;
  for (const auto& e : edits) {
    const auto at = [&](const Json& p) {
      return offset_of(text, {p.at("line").get<uint32_t>(), p.at("character").get<uint32_t>()});
    };
    sorted.push_back({at(e.at("range").at("start")), at(e.at("range").at("end")),
                      e.at("newText").get<std::string>()});
  }
  std::sort(sorted.begin(), sorted.end(), [](auto& a, auto& b) { return a.begin < b.begin; });
  std::string out;
  uint32_t from = 0;
  for (const Edit& e : sorted) {
    if (e.begin < from) continue;  // overlapping: the references never overlap
    out.append(text, from, e.begin - from);
    begins.push_back(static_cast<uint32_t>(out.size()));
    out += e.text;
    from = e.end;
  }
  out.append(text, from, std::string::npos);
  return out;
}

std::string line_of(const engine::CheckedDocument& doc, support::Span span) {
  if (!span.valid()) return {};
  const auto& file = doc.session->sources().file(span.file);
  return fmt::format(" (`{}` line {})", file.path(), file.line_col(span.begin).line);
}

}  // namespace

Json Server::rename(const Json& params) {
  const std::string new_name = params.at("newName");
  if (auto problem = grammar::name_problem(new_name))
    throw RpcError{kInvalidParams, "`" + new_name + "` cannot be a name: it " + *problem};
  if (builtin_function(new_name))
    throw RpcError{kInvalidParams, "`" + new_name + "` is a built-in function or law"};
  Analysis& a = analysis(params);
  if (!a.checked.file.valid()) throw RpcError{kInvalidParams, "the document could not be read"};
  std::string_view text = a.checked.session->sources().file(a.checked.file).text();
  auto id = engine::identifier_at(text, offset(a, params));
  const std::string old_name =
      id ? std::string(text.substr(id->first, id->second - id->first)) : std::string();
  if (!id || index(a).find(old_name).empty())
    throw RpcError{kInvalidParams, "there is no defined name here to rename"};
  Json refs = references(params);  // includeDeclaration defaults to true
  Json changes = Json::object();
  for (const auto& r : refs)
    changes[r["uri"].get<std::string>()].push_back({{"range", r["range"]}, {"newText", new_name}});
  check_rename(changes, params.at("textDocument").at("uri").get<std::string>(), old_name, new_name);
  return {{"changes", changes}};
}

// A rename that would change the model is refused: the edited buffers are checked as the
// document is, and (1) any diagnostic they have that the document did not (by code and
// message, the old name read as the new) is the reason; (2) the uses that resolve to the
// renamed definition must be exactly the renamed places — a use of the new name that was
// undefined, or named something else, would be captured; one of the old name that now
// resolves elsewhere would be lost.
void Server::check_rename(const Json& changes, const std::string& uri, const std::string& old_name,
                          const std::string& new_name) {
  engine::DocumentStore edited = store_;
  std::set<Place> renamed_places;
  for (const auto& [u, edits] : changes.items()) {
    const std::string path = path_for_uri(u);
    const engine::Document* open = store_.find(engine::DocumentStore::key(path));
    std::string text;
    if (open) {
      text = open->text;
    } else {
      std::ifstream in(path, std::ios::binary);
      if (!in) throw RpcError{kInvalidParams, "cannot read `" + path + "` to rename in it"};
      text.assign(std::istreambuf_iterator<char>(in), {});
    }
    std::vector<uint32_t> begins;
    edited.open(path, apply_edits(std::move(text), edits, begins), open ? open->version : 0);
    for (uint32_t b : begins) renamed_places.insert({engine::DocumentStore::key(path), b});
  }
  engine::CheckedDocument after = engine::check_document(edited, path_for_uri(uri), {}, overrides_);
  const auto refuse = [&](const std::string& why, support::Span span) {
    throw RpcError{kInvalidParams, fmt::format("renaming `{}` to `{}` would {}{}", old_name,
                                               new_name, why, line_of(after, span))};
  };
  std::map<std::string, int> before;
  for (const auto& d : analyses_.at(key_of(uri)).checked.diagnostics)
    ++before[diagnostic_key(d, renamed(d.message, old_name, new_name))];
  for (const auto& d : after.diagnostics)
    if (--before[diagnostic_key(d, d.message)] < 0)
      refuse(fmt::format("give the model a new {} {}: {}", support::severity_name(d.severity),
                         support::code_info(d.code).code, d.message),
             d.primary() ? d.primary()->span : support::Span{});
  const support::SourceManager& sm = after.session->sources();
  const auto place = [&](support::Span s) {
    return Place{engine::DocumentStore::key(sm.file(s.file).path()), s.begin};
  };
  engine::DocumentIndex index(after);
  std::set<Place> resolved;
  std::vector<support::Span> spans;
  for (const engine::NameDef* d : index.find(new_name)) {
    if (!renamed_places.count(place(d->name_span))) continue;
    for (support::Span s : index.references(*d))
      if (resolved.insert(place(s)).second) spans.push_back(s);
  }
  for (support::Span s : spans)
    if (!renamed_places.count(place(s)))
      refuse("make a use that named something else (or nothing) name it", s);
  if (resolved != renamed_places)
    refuse("leave a use of it naming something else", support::Span{});
}

}  // namespace sinew::lsp
