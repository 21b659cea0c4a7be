// `sinew check FILE...`: compile, verify and lint without solving.
// Extension points (for the lint engineer): `check_one` is the per-file pipeline, and
// `policy_for` builds the severity policy; a config file or suppression comments slot in there.
#include "cli/commands.hpp"
#include "cli/lint_config.hpp"
#include "cli/pipeline.hpp"
#include "cli/warning_flags.hpp"
#include "ir/lint/lint.hpp"

namespace sinew::cli {
namespace {

std::optional<support::SeverityPolicy> policy_for(const CheckArgs& args, Session& session) {
  return parse_warning_flags(args.common.warning_flags, session);
}

void check_one(const std::string& file, const frontend::CompileOptions& options, Session& session) {
  if (auto model = compile_and_verify(file, options, session)) lint::run(*model, session.diags());
}

}  // namespace

CLI::App* add_check(CLI::App& app, CheckArgs& args) {
  CLI::App* sub = app.add_subcommand("check", "compile, verify and lint without solving");
  sub->add_option("FILE", args.files, "the models (.sinew)")->required();
  add_common_options(*sub, args.common);
  return sub;
}

int run_check(const CheckArgs& args) {
  Session session;
  auto policy = policy_for(args, session);
  auto options = compile_options(args.common, session);
  if (policy && options) {
    LintConfigs configs;  // each model's nearest .sinew-lint.json, under the -W flags
    for (const auto& file : args.files) {
      session.diags().set_policy(
          configs.policy_for(file, *policy, session.sources(), session.diags()));
      check_one(file, *options, session);
    }
  }
  session.render(args.common);
  return session.exit_code();
}

}  // namespace sinew::cli
