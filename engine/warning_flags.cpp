#include "engine/warning_flags.hpp"

#include <fmt/format.h>

namespace sinew::engine {
namespace {

std::vector<std::string> every_code_and_name() {
  std::vector<std::string> out;
  for (const auto& info : support::all_codes()) {
    out.emplace_back(info.code);
    out.emplace_back(info.name);
  }
  return out;
}

// Resolves the code part of one flag, reporting an unknown one at its place in `-W<flag>`.
std::optional<support::Code> resolve(const std::string& flag, size_t prefix, Session& session) {
  std::string name = flag.substr(prefix);
  if (auto code = support::find_code(name)) return code;
  support::Span span = session.add_command_line("-W" + flag);
  span.begin = static_cast<uint32_t>(prefix + 2);
  auto d = session.diags().emit(support::Code::unknown_warning_flag, span,
                                fmt::format("unknown diagnostic `{}` in `-W{}`", name, flag),
                                "not a code or name");
  if (auto guess = support::closest_name(name, every_code_and_name()))
    d.help(fmt::format("did you mean `{}`?", *guess));
  else
    d.help("`sinew explain CODE` describes a code; codes are listed in docs/cli.md");
  return std::nullopt;
}

}  // namespace

std::optional<support::SeverityPolicy> parse_warning_flags(const std::vector<std::string>& flags,
                                                           Session& session) {
  support::SeverityPolicy policy;
  bool ok = true;
  for (const std::string& flag : flags) {
    using support::Severity;
    if (flag == "error") {
      policy.warnings_as_errors = true;
      continue;
    }
    bool disable = flag.rfind("no-", 0) == 0;
    bool as_error = flag.rfind("error=", 0) == 0;
    size_t prefix = disable ? 3 : as_error ? 6 : 0;
    std::optional<support::Code> code = resolve(flag, prefix, session);
    if (!code) {
      ok = false;
      continue;
    }
    std::optional<Severity> sev =
        disable ? std::nullopt : std::optional(as_error ? Severity::error : Severity::warning);
    // An error stays an error: only warnings can be silenced or downgraded.
    if (support::code_info(*code).default_severity == Severity::error) continue;
    policy.overrides.emplace_back(*code, sev);
  }
  if (!ok) return std::nullopt;
  return policy;
}

}  // namespace sinew::engine
