// `sinew explain CODE` and `sinew help [COMMAND]`.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "apps/sinew/commands.hpp"
#include "support/resources.hpp"

namespace sinew::cli {
namespace {

// The file `<name>.md` of the folder of `kind` (support/resources.hpp), or empty when there is
// none. A missing folder (a partial or moved installation) is said on stderr, once.
std::string read_page(support::Resource kind, std::string_view name) {
  const std::string dir = support::resource_dir(kind);
  if (dir.empty()) {
    std::fputs(fmt::format("note: no `{}` folder was found (set SINEW_PATH to a folder holding "
                           "`{}/`)\n",
                           support::resource_name(kind), support::resource_name(kind))
                   .c_str(),
               stderr);
    return {};
  }
  std::ifstream in(fmt::format("{}/{}.md", dir, name));
  if (!in) return {};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The long page diagnostics/<CODE>.md, or empty when the code has none yet.
std::string explain_page(std::string_view code) {
  return read_page(support::Resource::diagnostics, code);
}

int unknown_code(const ExplainArgs& args) {
  Session session;
  support::Span span = session.add_command_line("explain " + args.code);
  span.begin = 8;
  std::vector<std::string> names;
  for (const auto& info : support::all_codes()) {
    names.emplace_back(info.code);
    names.emplace_back(info.name);
  }
  auto d =
      session.diags().emit(support::Code::bad_option_value, span,
                           fmt::format("unknown diagnostic code `{}`", args.code), "no such code");
  if (auto guess = support::closest_name(args.code, names))
    d.help(fmt::format("did you mean `{}`?", *guess));
  d.commit();
  CommonOptions options;
  options.color = args.color;
  session.render(options);
  return kUsage;
}

}  // namespace

CLI::App* add_explain(CLI::App& app, ExplainArgs& args) {
  CLI::App* sub = app.add_subcommand("explain", "describe a diagnostic code (e.g. E0201) or name");
  sub->add_option("CODE", args.code, "a code like E0001 or a name like file-not-found")->required();
  sub->add_option("--color", args.color, "auto, always or never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  return sub;
}

int run_explain(const ExplainArgs& args) {
  auto code = support::find_code(args.code);
  if (!code) return unknown_code(args);
  const support::CodeInfo& info = support::code_info(*code);
  std::string out = fmt::format("{} ({}): {}\n{}\n", info.code, info.name,
                                support::severity_name(info.default_severity), info.summary);
  std::string page = explain_page(info.code);
  if (!page.empty()) out += "\n" + page;
  std::fwrite(out.data(), 1, out.size(), stdout);
  return kOk;
}

// The user guides of docs/ that `sinew help TOPIC` prints (the others are for developers);
// cmake/SinewInstall.cmake installs the same list to share/sinew/guides.
constexpr std::array<std::string_view, 5> kTopics = {"language", "tutorial", "lint", "ci",
                                                     "extensor"};

std::string topics() { return fmt::format("{}", fmt::join(kTopics, ", ")); }

CLI::App* add_help(CLI::App& app, HelpArgs& args) {
  CLI::App* sub =
      app.add_subcommand("help", "show the commands, one command's options, or a guide");
  sub->add_option("COMMAND", args.command, "a command, or a topic: " + topics());
  return sub;
}

int run_help(const CLI::App& app, const HelpArgs& args) {
  std::string names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == args.command) {
      std::fputs(sub->help().c_str(), stdout);
      return kOk;
    }
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  if (args.command.empty()) {
    // app.help() would show the selected sub-command, `help` itself: format the top level.
    std::fputs(
        app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal).c_str(),
        stdout);
    std::fputs(fmt::format("\nGuides: sinew help TOPIC, TOPIC one of {}\n", topics()).c_str(),
               stdout);
    return kOk;
  }
  if (std::find(kTopics.begin(), kTopics.end(), args.command) != kTopics.end()) {
    const std::string page = read_page(support::Resource::guides, args.command);
    if (!page.empty()) {
      std::fputs(page.c_str(), stdout);
      return kOk;
    }
  }
  std::fputs(fmt::format("error: no command or topic `{}`; the commands are {}; the topics {}\n",
                         args.command, names, topics())
                 .c_str(),
             stderr);
  return kUsage;
}

}  // namespace sinew::cli
