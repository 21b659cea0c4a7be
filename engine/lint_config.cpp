#include "engine/lint_config.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>
#include <system_error>

namespace sinew::engine {
namespace {

namespace fs = std::filesystem;
using support::Code;

// The span of the first `"key"` in the text, or of the whole file when not found.
support::Span span_of(support::FileId file, std::string_view text, const std::string& key) {
  std::string quoted = "\"" + key + "\"";
  size_t at = text.find(quoted);
  if (at == std::string_view::npos)
    return {file, 0, static_cast<uint32_t>(std::min<size_t>(text.size(), 1))};
  return {file, static_cast<uint32_t>(at), static_cast<uint32_t>(at + quoted.size())};
}

std::vector<std::string> warning_names() {
  std::vector<std::string> out;
  for (const auto& info : support::all_codes()) {
    if (info.default_severity != support::Severity::warning) continue;
    out.emplace_back(info.code);
    out.emplace_back(info.name);
  }
  return out;
}

std::optional<std::optional<support::Severity>> parse_level(const nlohmann::json& v) {
  if (!v.is_string()) return std::nullopt;
  const auto& s = v.get_ref<const std::string&>();
  if (s == "off" || s == "allow" || s == "none") return std::optional<support::Severity>{};
  if (s == "warning" || s == "warn") return std::optional(support::Severity::warning);
  if (s == "error" || s == "deny") return std::optional(support::Severity::error);
  return std::nullopt;
}

void read_rules(const nlohmann::json& rules, support::FileId file, std::string_view text,
                support::DiagnosticEngine& diags, support::SeverityPolicy& policy) {
  static const std::vector<std::string> names = warning_names();
  for (const auto& [key, value] : rules.items()) {
    auto code = support::find_code(key);
    if (!code || support::code_info(*code).default_severity != support::Severity::warning) {
      auto b = diags.emit(Code::lint_unknown_code, span_of(file, text, key),
                          "unknown lint code `" + key + "` in the lint config",
                          code ? "an error cannot be configured" : "not a warning code");
      if (auto near = support::closest_name(key, names)) b.help("did you mean `" + *near + "`?");
      continue;
    }
    auto level = parse_level(value);
    if (!level) {
      diags.emit(Code::lint_bad_config, span_of(file, text, key),
                 "the level of `" + key + "` must be \"off\", \"warning\" or \"error\"",
                 "bad level");
      continue;
    }
    policy.overrides.emplace_back(*code, *level);
  }
}

}  // namespace

std::optional<std::string> find_lint_config(const std::string& model_path) {
  std::error_code ec;
  fs::path dir = fs::absolute(fs::path(model_path), ec).parent_path();
  if (ec) return std::nullopt;
  for (int depth = 0; depth < 64 && !dir.empty(); ++depth) {
    fs::path candidate = dir / kLintConfigName;
    if (fs::is_regular_file(candidate, ec)) {
      // Named as the model was: relative to the working directory for a relative model path,
      // so diagnostics (and goldens) do not depend on where the checkout lives.
      if (fs::path(model_path).is_relative())
        return candidate.lexically_proximate(fs::current_path(ec)).generic_string();
      return candidate.string();
    }
    if (dir == dir.parent_path()) break;
    dir = dir.parent_path();
  }
  return std::nullopt;
}

support::SeverityPolicy load_lint_config(const std::string& path, support::SourceManager& sm,
                                         support::DiagnosticEngine& diags) {
  support::SeverityPolicy policy;
  support::LoadError error = support::LoadError::none;
  support::FileId file = sm.load(path, &error);
  if (!file.valid() || error != support::LoadError::none) {
    diags.emit_global(Code::lint_bad_config, "cannot read the lint config `" + path + "`");
    return policy;
  }
  std::string_view text = sm.file(file).text();
  nlohmann::json doc = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) {
    diags.emit(Code::lint_bad_config,
               {file, 0, static_cast<uint32_t>(std::min<size_t>(text.size(), 1))},
               "the lint config is not a JSON object; it is ignored", "not valid JSON");
    return policy;
  }
  for (const auto& [key, value] : doc.items()) {
    if (key == "rules" && value.is_object()) {
      read_rules(value, file, text, diags, policy);
    } else if (key == "warnings_as_errors" && value.is_boolean()) {
      policy.warnings_as_errors = value.get<bool>();
    } else if ((key == "sinew_lint_version" && value == 1) || key == "$schema") {
      continue;
    } else {
      diags.emit(Code::lint_bad_config, span_of(file, text, key),
                 "unknown or ill-typed key `" + key + "` in the lint config",
                 "expected `rules` (object), `warnings_as_errors` (bool) or "
                 "`sinew_lint_version` (1)");
    }
  }
  return policy;
}

support::SeverityPolicy merge_policies(const support::SeverityPolicy& config,
                                       const support::SeverityPolicy& command_line) {
  support::SeverityPolicy out;
  for (const auto& entry : config.overrides) {
    bool named = false;
    for (const auto& cli : command_line.overrides) named = named || cli.first == entry.first;
    if (!named) out.overrides.push_back(entry);
  }
  for (const auto& entry : command_line.overrides) out.overrides.push_back(entry);
  out.warnings_as_errors = config.warnings_as_errors || command_line.warnings_as_errors;
  return out;
}

support::SeverityPolicy LintConfigs::policy_for(const std::string& model_path,
                                                const support::SeverityPolicy& command_line,
                                                support::SourceManager& sm,
                                                support::DiagnosticEngine& diags) {
  auto path = find_lint_config(model_path);
  if (!path) return command_line;
  auto it = loaded_.find(*path);
  if (it == loaded_.end()) it = loaded_.emplace(*path, load_lint_config(*path, sm, diags)).first;
  return merge_policies(it->second, command_line);
}

}  // namespace sinew::engine
