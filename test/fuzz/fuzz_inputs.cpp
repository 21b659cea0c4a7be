#include "test/fuzz/fuzz_inputs.hpp"

#include <string>

#include "frontend/compile.hpp"
#include "grammar/syntax.hpp"
#include "lint/lint.hpp"
#include "ir/verify.hpp"
#include "support/diagnostics.hpp"
#include "support/source.hpp"

namespace sinew::fuzz {

namespace {
// Statements that loops and instances may generate per input: enough to reach every code
// path of the expander, small enough that one input takes milliseconds.
constexpr size_t kFuzzExpansionLimit = 20'000;
}  // namespace

bool parse_input(std::string_view text) {
  support::SourceManager sm;
  const support::FileId file = sm.add("fuzz.sinew", std::string(text));
  support::DiagnosticEngine diags(sm);
  syntax::File tree;
  return grammar::parse(file, sm, diags, tree);
}

bool compile_input(std::string_view text) {
  support::SourceManager sm;
  const support::FileId file = sm.add("fuzz.sinew", std::string(text));
  support::DiagnosticEngine diags(sm);
  frontend::CompileOptions options;
  options.expansion_limit = kFuzzExpansionLimit;
  std::optional<ir::Model> model = frontend::compile(file, sm, diags, options);
  if (!model) return false;
  if (!ir::verify(*model, diags)) return false;
  lint::run(*model, diags);
  return !diags.has_errors();
}

}  // namespace sinew::fuzz
