#include <fmt/format.h>

#include <algorithm>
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

void write_location(JsonWriter& w, const Span& s, const SourceManager& sm,
                    const std::string& text) {
  const SourceFile& f = sm.file(s.file);
  LineCol a = f.line_col(s.begin), b = f.line_col(s.end);
  w.begin_object();
  w.key("physicalLocation").begin_object();
  w.key("artifactLocation").begin_object();
  w.field("uri", std::filesystem::path(f.path()).lexically_normal().generic_string());
  w.field("uriBaseId", "SRCROOT");
  w.end_object();
  w.key("region").begin_object();
  w.field("startLine", a.line).field("startColumn", a.column);
  w.field("endLine", b.line).field("endColumn", b.column);
  w.field("byteOffset", s.begin).field("byteLength", s.end - s.begin);
  w.end_object();
  w.end_object();
  if (!text.empty()) w.key("message").begin_object().field("text", text).end_object();
  w.end_object();
}

/// The rules the results refer to, sorted by code (the whole registry is in docs/diagnostics/):
/// a document's size and content depend only on its findings.
std::vector<Code> used_rules(const std::vector<Diagnostic>& ds) {
  std::vector<Code> used;
  for (const auto& d : ds) used.push_back(d.code);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  return used;
}

void write_rules(JsonWriter& w, const std::vector<Code>& rules) {
  w.key("rules").begin_array();
  for (Code code : rules) {
    const CodeInfo& info = code_info(code);
    w.begin_object();
    w.field("id", info.code).field("name", info.name);
    w.key("shortDescription").begin_object().field("text", info.summary).end_object();
    w.key("defaultConfiguration")
        .begin_object()
        .field("level", sarif_level(info.default_severity))
        .end_object();
    w.field("helpUri", fmt::format("docs/diagnostics/{}.md", info.code));
    w.end_object();
  }
  w.end_array();
}

void write_result(JsonWriter& w, const Diagnostic& d, const SourceManager& sm,
                  const std::vector<Code>& rules) {
  const CodeInfo& info = code_info(d.code);
  const auto index = std::lower_bound(rules.begin(), rules.end(), d.code) - rules.begin();
  w.begin_object();
  w.field("ruleId", info.code).field("ruleIndex", static_cast<size_t>(index));
  w.field("level", sarif_level(d.severity));
  w.key("message").begin_object().field("text", d.message).end_object();
  w.key("locations").begin_array();
  if (const Label* p = d.primary()) write_location(w, p->span, sm, "");
  w.end_array();
  w.key("relatedLocations").begin_array();
  for (const auto& l : d.labels)
    if (!l.primary) write_location(w, l.span, sm, l.text);
  for (const auto& c : d.children)
    if (c.span && c.span->valid()) write_location(w, *c.span, sm, c.message);
  w.end_array();
  if (d.suppressed)
    w.key("suppressions")
        .begin_array()
        .begin_object()
        .field("kind", "inSource")
        .end_object()
        .end_array();
  w.end_object();
}

}  // namespace

std::string render_sarif(const std::vector<Diagnostic>& ds, const SourceManager& sm,
                         std::string_view tool_version) {
  JsonWriter w;
  w.begin_object();
  w.field("$schema", "https://json.schemastore.org/sarif-2.1.0.json");
  w.field("version", "2.1.0");
  w.key("runs").begin_array().begin_object();
  w.key("tool").begin_object().key("driver").begin_object();
  w.field("name", "sinew").field("version", tool_version);
  const std::vector<Code> rules = used_rules(ds);
  write_rules(w, rules);
  w.end_object().end_object();
  w.field("columnKind", "unicodeCodePoints");
  w.key("results").begin_array();
  for (const auto& d : ds) write_result(w, d, sm, rules);
  w.end_array();
  w.end_object().end_array();
  w.end_object();
  return w.take() + "\n";
}

}  // namespace sinew::support
