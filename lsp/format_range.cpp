#include "lsp/format_range.hpp"

#include <algorithm>

#include "engine/format.hpp"
#include "lsp/server.hpp"
#include "support/source.hpp"

namespace sinew::lsp {
namespace {

struct Line {
  uint32_t begin = 0, end = 0;  ///< the content, without "\n" (and without a final "\r")
  uint32_t next = 0;            ///< where the next line starts
  bool blank = false;
};

std::vector<Line> lines_of(std::string_view text) {
  std::vector<Line> out;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t nl = text.find('\n', pos);
    size_t stop = nl == std::string_view::npos ? text.size() : nl;
    size_t end = stop > pos && text[stop - 1] == '\r' ? stop - 1 : stop;
    bool blank = text.substr(pos, end - pos).find_first_not_of(" \t\f\v") == std::string::npos;
    size_t next = nl == std::string_view::npos ? text.size() : nl + 1;
    out.push_back({static_cast<uint32_t>(pos), static_cast<uint32_t>(end),
                   static_cast<uint32_t>(next), blank});
    pos = next;
  }
  return out;
}

}  // namespace

std::optional<std::string> laid_out(const support::SourceFile& file) {
  engine::Session session;
  const support::FileId id = session.sources().add(file.path(), std::string(file.text()));
  return engine::format_file(id, session);
}

std::optional<std::vector<TextEdit>> range_edits(std::string_view original,
                                                 std::string_view laid_out, uint32_t first_line,
                                                 uint32_t last_line) {
  const std::vector<Line> a = lines_of(original), b = lines_of(laid_out);
  std::vector<const Line*> formatted;
  for (const Line& l : b)
    if (!l.blank) formatted.push_back(&l);
  std::vector<TextEdit> edits;
  size_t k = 0;  // the next formatted non-blank line
  for (uint32_t i = 0; i < a.size(); ++i) {
    const Line& l = a[i];
    if (!l.blank) {
      if (k == formatted.size()) return std::nullopt;
      const Line& f = *formatted[k++];
      std::string_view want = laid_out.substr(f.begin, f.end - f.begin);
      if (i >= first_line && i <= last_line && original.substr(l.begin, l.end - l.begin) != want)
        edits.push_back({l.begin, l.end, std::string(want)});
      continue;
    }
    uint32_t j = i;  // the blank run [i, j]
    while (j + 1 < a.size() && a[j + 1].blank) ++j;
    if (i >= first_line && j <= last_line) {
      const bool edge = i == 0 || j + 1 == a.size();  // leading or trailing: dropped
      uint32_t from = edge ? l.begin : a[i].next;     // else one empty line stays
      if (!edge && a[i].end > a[i].begin) edits.push_back({a[i].begin, a[i].end, ""});
      if (a[j].next > from) edits.push_back({from, a[j].next, ""});
    }
    i = j;
  }
  if (k != formatted.size()) return std::nullopt;
  return edits;
}

// textDocument/rangeFormatting: the document, its whole layout (verified as `sinew fmt`
// verifies it), the range's edits.
Json Server::range_formatting(const Json& params) {
  Analysis& a = analysis(params);
  if (!a.checked.file.valid()) return Json::array();
  const auto& file = a.checked.session->sources().file(a.checked.file);
  std::optional<std::string> layout = laid_out(file);
  if (!layout) return Json::array();  // does not parse: its diagnostics say why
  const Json& range = params.at("range");
  auto first = range.at("start").at("line").get<uint32_t>();
  auto last = range.at("end").at("line").get<uint32_t>();
  if (last > first && range.at("end").at("character").get<uint32_t>() == 0) --last;
  auto edits = range_edits(file.text(), *layout, first, std::max(first, last));
  Json out = Json::array();
  for (const TextEdit& e : edits.value_or(std::vector<TextEdit>{}))
    out.push_back({{"range", range_of(file, e.begin, e.end)}, {"newText", e.text}});
  return out;
}

}  // namespace sinew::lsp
