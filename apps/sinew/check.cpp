// `sinew check FILE...`: compile, verify and lint without solving.
// Extension points (for the lint engineer): `check_one` is the per-file pipeline, and
// `policy_for` builds the severity policy; a config file or suppression comments slot in there.
// Every file is checked on its own merits: an error (even an internal one) in one file stops
// neither the others nor the rendering of what was found so far.
#include <cstdlib>
#include <exception>
#include <new>
#include <stdexcept>

#include "apps/sinew/commands.hpp"
#include "engine/lint_config.hpp"
#include "engine/pipeline.hpp"
#include "engine/warning_flags.hpp"
#include "report/engine_names.hpp"
#include "lint/lint.hpp"

namespace sinew::cli {
namespace {

std::optional<support::SeverityPolicy> policy_for(const CheckArgs& args, Session& session) {
  return parse_warning_flags(args.common.warning_flags, session);
}

// Fault injection for the tests of the internal-error path: SINEW_TEST_THROW=SUFFIX throws
// while checking each file whose path ends with SUFFIX (`@start`: before any file).
void test_fault(std::string_view where) {
  const char* want = std::getenv("SINEW_TEST_THROW");
  if (want && *want && where.ends_with(want))
    throw std::logic_error("injected by SINEW_TEST_THROW");
}

void check_one(const std::string& file, const frontend::CompileOptions& options, Session& session) {
  test_fault(file);
  if (auto model = compile_and_verify(file, options, session))
    lint::run(*model, session.diags(), engine::lint_options(options));
}

// check_one, with a bug (an exception) reported as E0009 among the other diagnostics.
void check_one_guarded(const std::string& file, const frontend::CompileOptions& options,
                       Session& session) {
  std::string what;
  try {
    check_one(file, options, session);
    return;
  } catch (const std::bad_alloc&) {
    what = "out of memory";
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
    what = "unknown exception";
  }
  session.diags()
      .emit_global(support::Code::internal_error,
                   "internal error while checking `" + file + "`: " + what)
      .note("this is a bug in sinew; the other files were checked");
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
  test_fault("@start");
  auto policy = policy_for(args, session);
  auto options = compile_options(args.common, session);
  if (policy && options) {
    LintConfigs configs;  // each model's nearest .sinew-lint.json, under the -W flags
    for (const auto& file : args.files) {
      // A config's own problems (W1017, W1018) are under the command line's -W flags.
      session.diags().set_policy(*policy);
      session.diags().set_policy(
          configs.policy_for(file, *policy, session.sources(), session.diags()));
      check_one_guarded(file, *options, session);
    }
  }
  session.render(args.common);
  return session.exit_code();
}

}  // namespace sinew::cli
