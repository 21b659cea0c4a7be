// `sinew lsp`: the language server on standard input and output (lsp/, docs/lsp.md).
#include <csignal>
#include <iostream>

#include "apps/sinew/commands.hpp"
#include "lsp/server.hpp"

namespace sinew::cli {

CLI::App* add_lsp(CLI::App& app, LspArgs& args) {
  CLI::App* sub = app.add_subcommand("lsp", "the language server (LSP 3.17 over stdio)");
  sub->add_flag("--stdio", args.stdio, "talk over standard input and output (the default)");
  return sub;
}

int run_lsp(const LspArgs& args) {
  (void)args;
  std::signal(SIGPIPE, SIG_IGN);  // a client that goes away is an error on write, not a signal
  std::ios::sync_with_stdio(false);
  std::cin.tie(nullptr);
  return lsp::serve(std::cin, std::cout);
}

}  // namespace sinew::cli
