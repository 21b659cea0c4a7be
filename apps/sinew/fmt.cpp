// `sinew fmt FILE... [--check]`: the canonical layout (engine/format.hpp), written in place
// atomically, or with --check only reported (E0050 at the first line that would change).
// `-` reads standard input and writes the result to standard output.
#include <fmt/format.h>

#include "apps/sinew/commands.hpp"
#include "engine/format.hpp"
#include "report/output.hpp"

namespace sinew::cli {
namespace {

// The span of the first line where `laid_out` differs from the file's text.
support::Span first_changed_line(support::FileId file, std::string_view text,
                                 std::string_view laid_out) {
  size_t i = 0;
  while (i < text.size() && i < laid_out.size() && text[i] == laid_out[i]) ++i;
  size_t begin = i == 0 ? 0 : text.rfind('\n', i - 1);
  begin = begin == std::string_view::npos || i == 0 ? 0 : begin + 1;
  if (begin >= text.size() && begin > 0) begin = text.rfind('\n', begin - 1) + 1;
  size_t end = text.find('\n', begin);
  if (end == std::string_view::npos) end = text.size();
  return {file, static_cast<uint32_t>(begin), static_cast<uint32_t>(end)};
}

void report_unformatted(const std::string& path, support::FileId file, std::string_view text,
                        std::string_view laid_out, Session& session) {
  session.diags()
      .emit(support::Code::not_formatted, first_changed_line(file, text, laid_out),
            fmt::format("`{}` is not in `sinew fmt`'s layout", path), "first line that changes")
      .help(fmt::format("run `sinew fmt {}` to lay it out", path));
}

void format_one(const std::string& path, bool check, Session& session) {
  auto file = frontend::load_source(path, session.sources(), session.diags());
  if (!file) return;
  auto laid_out = engine::format_file(*file, session);
  if (!laid_out) return;
  const auto& source = session.sources().file(*file);
  std::string_view text = source.text();
  std::string with_bom;
  if (source.had_bom()) {  // kept: the file's text is compared and written with it
    with_bom = "\xEF\xBB\xBF" + std::string(text);
    laid_out->insert(0, "\xEF\xBB\xBF");
    text = with_bom;
  }
  const bool stdin_file = path == "-";
  if (check) {
    if (*laid_out != text) report_unformatted(path, *file, text, *laid_out, session);
  } else if (stdin_file) {
    write_output(*laid_out, "-", session);
  } else if (*laid_out != text) {
    write_output(*laid_out, path, session);
  }
}

}  // namespace

CLI::App* add_fmt(CLI::App& app, FmtArgs& args) {
  CLI::App* sub = app.add_subcommand("fmt", "lay model files out in the canonical layout");
  sub->add_option("FILE", args.files, "the models (.sinew); `-` reads stdin, writes stdout")
      ->required();
  sub->add_flag("--check", args.check,
                "change nothing: report each file that is not laid out (E0050, exit 1)");
  sub->add_option("--color", args.common.color, "colour diagnostics: auto, always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  sub->add_option("--diagnostics-format", args.common.diagnostics_format,
                  "diagnostics on stderr as text, json or sarif")
      ->check(CLI::IsMember({"text", "json", "sarif"}));
  return sub;
}

int run_fmt(const FmtArgs& args) {
  Session session;
  for (const auto& path : args.files) format_one(path, args.check, session);
  session.render(args.common);
  return session.exit_code();
}

}  // namespace sinew::cli
