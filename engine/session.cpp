#include "engine/session.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "support/render.hpp"

#ifndef SINEW_VERSION
#define SINEW_VERSION "0.0.0"
#endif

namespace sinew::engine {

std::string_view version() { return SINEW_VERSION; }

support::Span Session::add_command_line(std::string text) {
  auto size = static_cast<uint32_t>(text.size());
  support::FileId id = sm_.add("<command line>", std::move(text));
  return support::Span{id, 0, size};
}

bool use_color(const std::string& color) {
  if (color == "always") return true;
  if (color == "never") return false;
  const char* term = std::getenv("TERM");
  bool dumb = term && std::strcmp(term, "dumb") == 0;
  return isatty(STDERR_FILENO) && !std::getenv("NO_COLOR") && !dumb;
}

void Session::render(const CommonOptions& options) const {
  std::vector<support::Diagnostic> ds = diags_.sorted();
  std::string out;
  if (options.diagnostics_format == "json") {
    out = support::render_json(ds, sm_);
  } else if (options.diagnostics_format == "sarif") {
    out = support::render_sarif(ds, sm_, version());
  } else {
    support::TextOptions text;
    text.color = use_color(options.color);
    text.error_limit = options.error_limit;
    out = support::render_text_all(ds, sm_, text);
  }
  std::fwrite(out.data(), 1, out.size(), stderr);
  std::fflush(stderr);
}

bool is_usage_code(support::Code code) {
  using support::Code;
  return code == Code::file_not_found || code == Code::file_is_directory ||
         code == Code::file_unreadable || code == Code::file_too_large ||
         code == Code::bad_option_value || code == Code::output_unwritable ||
         code == Code::unknown_warning_flag || code == Code::studio_port_unavailable;
}

int Session::exit_code() const {
  bool usage = false;
  for (const auto& d : diags_.diagnostics())
    if (d.severity == support::Severity::error && !d.suppressed && is_usage_code(d.code))
      usage = true;
  if (usage) return kUsage;
  return diags_.has_errors() ? kErrors : kOk;
}

}  // namespace sinew::engine
