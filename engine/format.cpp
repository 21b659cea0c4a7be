#include "engine/format.hpp"

#include <fmt/format.h>

#include "engine/documents.hpp"
#include "grammar/format.hpp"
#include "grammar/syntax.hpp"
#include "ir/print.hpp"

namespace sinew::engine {
namespace {

// What a text means, as far as anyone can observe it without its layout: the verified IR
// (without source locations) and every diagnostic's code and message, in order.
std::string meaning(const std::string& path, const std::string& text,
                    const frontend::CompileOptions& options) {
  DocumentStore store;
  store.open(path, text, 0);
  CheckedDocument checked = check_document(store, path, options);
  std::string out = checked.model ? ir::print(*checked.model, false) : "(no model)\n";
  for (const auto& d : checked.diagnostics)
    out += fmt::format("{} {}\n", support::code_info(d.code).code, d.message);
  return out;
}

// The first line where `a` and `b` differ, for the bug report.
std::string first_difference(const std::string& a, const std::string& b) {
  size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  const size_t start = a.rfind('\n', i == 0 ? 0 : i - 1);
  const size_t from = start == std::string::npos ? 0 : start + 1;
  const auto line = [&](const std::string& s) { return s.substr(from, s.find('\n', from) - from); };
  return fmt::format("before: `{}`; after: `{}`", line(a), line(b));
}

}  // namespace

std::optional<std::string> format_file(support::FileId file, Session& session,
                                       const frontend::CompileOptions& options) {
  const auto& source = session.sources().file(file);
  const std::string text(source.text());
  syntax::File tree;
  const size_t errors_before = session.diags().error_count();
  grammar::parse(file, session.sources(), session.diags(), tree);
  if (session.diags().error_count() > errors_before) return std::nullopt;
  std::string laid_out = grammar::format_source(text);
  if (laid_out == text) return laid_out;
  const std::string path(source.path());
  const std::string before = meaning(path, text, options);
  const std::string after = meaning(path, laid_out, options);
  if (before != after) {
    session.diags()
        .emit_global(
            support::Code::internal_error,
            fmt::format("`sinew fmt` would change what `{}` means; it is left as it is", path))
        .note(first_difference(before, after))
        .note("this is a bug in sinew: please report it with the file");
    return std::nullopt;
  }
  return laid_out;
}

}  // namespace sinew::engine
