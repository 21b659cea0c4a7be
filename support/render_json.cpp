#include <fmt/format.h>

#include "support/json_writer.hpp"
#include "support/render.hpp"

// Every string goes through the JsonWriter, which writes valid UTF-8 whatever bytes a file name
// or a source line holds (json_escape).
namespace sinew::support {
namespace {

void write_span(JsonWriter& w, const Span& s, bool primary, const std::string& label,
                const SourceManager& sm) {
  const SourceFile& f = sm.file(s.file);
  LineCol a = f.line_col(s.begin), b = f.line_col(s.end);
  w.begin_object();
  w.field("file", f.path());
  w.field("byte_start", s.begin).field("byte_end", s.end);
  w.field("line_start", a.line).field("column_start", a.column);
  w.field("line_end", b.line).field("column_end", b.column);
  w.field("is_primary", primary);
  w.key("label");
  if (label.empty())
    w.null();
  else
    w.value(label);
  w.end_object();
}

}  // namespace

std::string render_json(const std::vector<Diagnostic>& ds, const SourceManager& sm) {
  JsonWriter w;
  w.begin_object();
  w.field("sinew_diagnostics_version", 1);
  w.key("diagnostics").begin_array();
  for (const auto& d : ds) {
    const CodeInfo& info = code_info(d.code);
    w.begin_object();
    w.field("code", info.code).field("name", info.name);
    w.field("level", severity_name(d.severity)).field("message", d.message);
    // Kept as SARIF keeps them (`suppressions`): a `% sinew: allow` comment silenced it.
    w.field("suppressed", d.suppressed);
    w.key("spans").begin_array();
    for (const auto& l : d.labels) write_span(w, l.span, l.primary, l.text, sm);
    w.end_array();
    w.key("children").begin_array();
    for (const auto& c : d.children) {
      w.begin_object();
      w.field("level", severity_name(c.level)).field("message", c.message);
      w.key("spans").begin_array();
      if (c.span && c.span->valid()) write_span(w, *c.span, true, "", sm);
      w.end_array();
      w.end_object();
    }
    w.end_array();
    if (!d.fixes.empty()) {  // machine-applicable: replace each span's text
      w.key("fixes").begin_array();
      for (const auto& f : d.fixes) {
        w.begin_object();
        w.field("message", f.message).field("replacement", f.replacement);
        w.key("span");
        write_span(w, f.span, true, "", sm);
        w.end_object();
      }
      w.end_array();
    }
    w.field("rendered", render_text(d, sm));
    w.end_object();
  }
  w.end_array();
  w.end_object();
  return w.take() + "\n";
}

}  // namespace sinew::support
