// SARIF 2.1.0, shaped for code-scanning services (GitHub rejects a whole upload for one result
// without a location): located diagnostics are results; diagnostics without a place (a missing
// file, an internal error) are tool execution notifications, as the spec intends.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "support/json_writer.hpp"
#include "support/render.hpp"

namespace sinew::support {
namespace {

std::string_view sarif_level(Severity s) {
  switch (s) {
    case Severity::error:
      return "error";
    case Severity::warning:
      return "warning";
    default:
      return "note";
  }
}

bool is_located(const Diagnostic& d) { return d.primary() != nullptr; }

// An RFC 3986 path: unreserved characters and `/` as they are, every other byte (space, `%`,
// `#`, non-ASCII and invalid UTF-8) percent-encoded, so that the URI is valid ASCII.
std::string percent_encode(std::string_view path) {
  static constexpr std::string_view kKeep = "-._~/!$&'()*+,;=:@";
  std::string out;
  for (char ch : path) {
    auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) && c < 0x80)
      out += ch;
    else if (kKeep.find(ch) != std::string_view::npos)
      out += ch;
    else
      out += fmt::format("%{:02X}", c);
  }
  return out;
}

// An absolute path becomes a file:// URI; a relative one stays relative to SRCROOT (the folder
// sinew ran in, normally the repository root, where code scanning resolves it).
void write_artifact(JsonWriter& w, const std::string& path) {
  std::filesystem::path p = std::filesystem::path(path).lexically_normal();
  w.key("artifactLocation").begin_object();
  if (p.is_absolute()) {
    w.field("uri", "file://" + percent_encode(p.generic_string()));
  } else {
    w.field("uri", percent_encode(p.generic_string()));
    w.field("uriBaseId", "SRCROOT");
  }
  w.end_object();
}

void write_location(JsonWriter& w, const Span& s, const SourceManager& sm,
                    const std::string& text) {
  const SourceFile& f = sm.file(s.file);
  LineCol a = f.line_col(s.begin), b = f.line_col(s.end);
  w.begin_object();
  w.key("physicalLocation").begin_object();
  write_artifact(w, f.path());
  w.key("region").begin_object();
  w.field("startLine", a.line).field("startColumn", a.column);
  w.field("endLine", b.line).field("endColumn", b.column);
  w.field("byteOffset", s.begin).field("byteLength", s.end - s.begin);
  w.end_object();
  w.end_object();
  if (!text.empty()) w.key("message").begin_object().field("text", text).end_object();
  w.end_object();
}

/// The codes of the located (or unlocated) diagnostics, sorted: a document's size and content
/// depend only on its findings (the whole registry is in docs/diagnostics/).
std::vector<Code> used_codes(const std::vector<Diagnostic>& ds, bool located) {
  std::vector<Code> used;
  for (const auto& d : ds)
    if (is_located(d) == located) used.push_back(d.code);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  return used;
}

size_t index_of(const std::vector<Code>& codes, Code c) {
  return static_cast<size_t>(std::lower_bound(codes.begin(), codes.end(), c) - codes.begin());
}

// One reportingDescriptor. The registry's summary is the help text; the long page is local
// (docs/diagnostics/CODE.md, `sinew explain CODE`), so there is no helpUri to point at.
void write_descriptors(JsonWriter& w, std::string_view key, const std::vector<Code>& codes) {
  w.key(key).begin_array();
  for (Code code : codes) {
    const CodeInfo& info = code_info(code);
    std::string help = fmt::format("{}. `sinew explain {}` (docs/diagnostics/{}.md) has more.",
                                   info.summary, info.code, info.code);
    if (!help.empty())
      help[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(help[0])));
    w.begin_object();
    w.field("id", info.code).field("name", info.name);
    w.key("shortDescription").begin_object().field("text", info.summary).end_object();
    w.key("help").begin_object().field("text", help).end_object();
    w.key("defaultConfiguration")
        .begin_object()
        .field("level", sarif_level(info.default_severity))
        .end_object();
    w.end_object();
  }
  w.end_array();
}

// SARIF's `fixes`: each a description and one artifact change replacing a region's text.
void write_fixes(JsonWriter& w, const Diagnostic& d, const SourceManager& sm) {
  w.key("fixes").begin_array();
  for (const auto& f : d.fixes) {
    const SourceFile& file = sm.file(f.span.file);
    LineCol a = file.line_col(f.span.begin), b = file.line_col(f.span.end);
    w.begin_object();
    w.key("description").begin_object().field("text", f.message).end_object();
    w.key("artifactChanges").begin_array().begin_object();
    write_artifact(w, file.path());
    w.key("replacements").begin_array().begin_object();
    w.key("deletedRegion").begin_object();
    w.field("startLine", a.line).field("startColumn", a.column);
    w.field("endLine", b.line).field("endColumn", b.column);
    w.end_object();
    w.key("insertedContent").begin_object().field("text", f.replacement).end_object();
    w.end_object().end_array();
    w.end_object().end_array();
    w.end_object();
  }
  w.end_array();
}

void write_result(JsonWriter& w, const Diagnostic& d, const SourceManager& sm,
                  const std::vector<Code>& rules) {
  const CodeInfo& info = code_info(d.code);
  w.begin_object();
  w.field("ruleId", info.code).field("ruleIndex", index_of(rules, d.code));
  w.field("level", sarif_level(d.severity));
  w.key("message").begin_object().field("text", d.message).end_object();
  w.key("locations").begin_array();
  write_location(w, d.primary()->span, sm, "");
  w.end_array();
  w.key("relatedLocations").begin_array();
  for (const auto& l : d.labels)
    if (!l.primary) write_location(w, l.span, sm, l.text);
  for (const auto& c : d.children)
    if (c.span && c.span->valid()) write_location(w, *c.span, sm, c.message);
  w.end_array();
  if (!d.fixes.empty()) write_fixes(w, d, sm);
  if (d.suppressed)
    w.key("suppressions")
        .begin_array()
        .begin_object()
        .field("kind", "inSource")
        .end_object()
        .end_array();
  w.end_object();
}

// The run's one invocation: whether sinew could do its work, and what stopped it (unlocated
// diagnostics, whose text names the file or the failure).
void write_invocation(JsonWriter& w, const std::vector<Diagnostic>& ds,
                      const std::vector<Code>& notes) {
  bool ok = std::none_of(ds.begin(), ds.end(), [](const Diagnostic& d) {
    return !is_located(d) && d.severity == Severity::error && !d.suppressed;
  });
  w.key("invocations").begin_array().begin_object();
  w.field("executionSuccessful", ok);
  w.key("toolExecutionNotifications").begin_array();
  for (const auto& d : ds) {
    if (is_located(d)) continue;
    w.begin_object();
    w.key("descriptor")
        .begin_object()
        .field("id", code_info(d.code).code)
        .field("index", index_of(notes, d.code))
        .end_object();
    w.field("level", sarif_level(d.severity));
    w.key("message").begin_object().field("text", d.message).end_object();
    w.end_object();
  }
  w.end_array();
  w.end_object().end_array();
}

}  // namespace

std::string render_sarif(const std::vector<Diagnostic>& ds, const SourceManager& sm,
                         std::string_view tool_version) {
  const std::vector<Code> rules = used_codes(ds, true), notes = used_codes(ds, false);
  JsonWriter w;
  w.begin_object();
  w.field("$schema", "https://json.schemastore.org/sarif-2.1.0.json");
  w.field("version", "2.1.0");
  w.key("runs").begin_array().begin_object();
  w.key("tool").begin_object().key("driver").begin_object();
  w.field("name", "sinew").field("version", tool_version);
  write_descriptors(w, "rules", rules);
  if (!notes.empty()) write_descriptors(w, "notifications", notes);
  w.end_object().end_object();
  write_invocation(w, ds, notes);
  // Relative URIs are relative to the folder sinew ran in; its absolute path is left out so
  // that the document does not depend on where the checkout lives.
  w.key("originalUriBaseIds").begin_object().key("SRCROOT").begin_object();
  w.key("description")
      .begin_object()
      .field("text", "the working directory of sinew check (normally the repository root)")
      .end_object();
  w.end_object().end_object();
  w.field("columnKind", "unicodeCodePoints");
  w.key("results").begin_array();
  for (const auto& d : ds)
    if (is_located(d)) write_result(w, d, sm, rules);
  w.end_array();
  w.end_object().end_array();
  w.end_object();
  return w.take() + "\n";
}

}  // namespace sinew::support
