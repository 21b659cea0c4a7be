// `import "path/file.sinew"` (relative to the importing file, then CompileOptions::import_paths)
// and `import module` (module.sinew of the stdlib folder, stdlib_dir()). Each file is elaborated
// once, into the top-level scope; a file that imports one of the files importing it is a cycle,
// reported with the chain.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>

#include "frontend/lower.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Stmt;
namespace fs = std::filesystem;

namespace {
/// A file importing a file importing ..., at most this deep.
constexpr size_t kMaxImportDepth = 64;
}  // namespace

// Never throws: /dev/stdin and `<(...)` resolve to `pipe:[N]`, which has no canonical form.
std::string canonical_path(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal().string() : c.string();
}

namespace {

// The names of the stdlib's modules (its `.sinew` files), sorted; empty without a stdlib.
std::vector<std::string> stdlib_modules(const CompileOptions& opt) {
  std::vector<std::string> out;
  const std::string dir = stdlib_dir(opt);
  std::error_code ec;
  if (dir.empty()) return out;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".sinew") out.push_back(it->path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<std::string> import_candidates(bool quoted, const std::string& text,
                                           const std::string& importing,
                                           const CompileOptions& options) {
  std::vector<std::string> out;
  if (quoted) {
    fs::path rel(text);
    fs::path here = fs::path(importing).parent_path();
    out.push_back((rel.is_absolute() ? rel : here / rel).string());
    for (const auto& dir : options.import_paths) out.push_back((fs::path(dir) / rel).string());
  } else if (const std::string dir = stdlib_dir(options); !dir.empty()) {
    out.push_back((fs::path(dir) / (text + ".sinew")).string());
  }
  return out;
}

std::optional<std::string> resolve_import(bool quoted, const std::string& text,
                                          const std::string& importing,
                                          const CompileOptions& options) {
  for (const auto& c : import_candidates(quoted, text, importing, options)) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return canonical_path(c);
  }
  return std::nullopt;
}

std::optional<std::string> Lowerer::find_import(const syntax::Expr& what) {
  const bool quoted = what.kind == syntax::ExprKind::string;
  if (!quoted && what.kind != syntax::ExprKind::name) {
    diags_.emit(Code::wrong_type, what.span,
                "`import` takes a file name in quotes or a stdlib module", "not a file or module");
    return std::nullopt;
  }
  const std::string& importing = sm_.file(file_stack_.back()).path();
  if (auto found = resolve_import(quoted, what.text, importing, opt_)) return found;
  const std::vector<std::string> candidates = import_candidates(quoted, what.text, importing, opt_);
  auto b = diags_.emit(Code::import_not_found, what.span,
                       what.kind == syntax::ExprKind::string
                           ? "cannot find file `" + what.text + "` to import"
                           : "there is no stdlib module `" + what.text + "`",
                       "not found");
  if (what.kind == syntax::ExprKind::name) {
    const std::vector<std::string> modules = stdlib_modules(opt_);
    if (auto close = support::closest_name(what.text, modules))
      b.fix_if(what.span, what.text, *close, "did you mean `" + *close + "`?");
    if (!modules.empty())
      b.note("the stdlib modules are " + fmt::format("`{}`", fmt::join(modules, "`, `")));
    else
      b.note("stdlib modules are the `.sinew` files of the stdlib folder, e.g. `import materials`");
    // A moved or partial installation: say where the folder is looked for.
    if (candidates.empty())
      b.note("no stdlib folder was found: set SINEW_PATH to a folder holding `stdlib/`");
  } else {
    for (const auto& c : candidates) b.note("looked for `" + c + "`");
  }
  return std::nullopt;
}

void Lowerer::import(const Stmt& s) {
  if (current_case_ >= 0 || !prefix_.empty()) {
    diags_.emit(Code::misplaced_statement, s.head_span,
                "`import` belongs at the top level of a file", "not allowed here");
    return;
  }
  if (!check_args(s, 1, 1, {}, "import \"file.sinew\" | import module")) return;
  auto path = find_import(*positional(s)[0]->value);
  if (!path) return;
  for (size_t i = 0; i < file_stack_.size(); ++i) {
    if (canonical_path(sm_.file(file_stack_[i]).path()) != *path) continue;
    std::string chain;
    for (size_t k = i; k < file_stack_.size(); ++k)
      chain += "`" + sm_.file(file_stack_[k]).path() + "` -> ";
    chain += "`" + sm_.file(file_stack_[i]).path() + "`";
    diags_
        .emit(Code::import_cycle, s.span, "import cycle: this file imports a file that imports it",
              "closes the cycle")
        .note("the chain is " + chain);
    return;
  }
  if (!imported_.insert(*path).second) return;  // each file once
  if (file_stack_.size() >= kMaxImportDepth) {
    // Each level recurses, and every entity of the deepest file carries a frame per level:
    // a chain of 3,000 imports took 77 s and 2 GB.
    diags_
        .emit(Code::expansion_limit, s.span,
              "imports are nested more than " + std::to_string(kMaxImportDepth) + " files deep",
              "one file too many")
        .help("import the files side by side from one file, not each from the one before");
    limit_hit_ = true;
    return;
  }
  support::LoadError error = support::LoadError::none;
  support::FileId f = sm_.load(*path, &error);
  if (error != support::LoadError::none || !f.valid()) {
    diags_.emit(Code::import_not_found, s.span,
                "cannot read `" + *path + "`" + read_error_reason(sm_.last_load_errno()),
                "import failed");
    return;
  }
  auto file = std::make_unique<syntax::File>();
  grammar::parse(f, sm_, diags_, *file);
  push_context(
      {support::Severity::note, "in file `" + sm_.file(f).path() + "` imported here", s.span});
  file_stack_.push_back(f);
  lower_stmts_of(*file);
  file_stack_.pop_back();
  pop_context();
  files_.push_back(std::move(file));
}

}  // namespace sinew::frontend
