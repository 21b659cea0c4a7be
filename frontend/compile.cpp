// compile_file / compile: load, parse, elaborate, lower. Nothing here throws: every user
// mistake is a diagnostic, and an internal failure becomes E0009.
#include "frontend/compile.hpp"

#include <cstring>
#include <exception>

#include "frontend/lower.hpp"
#include "frontend/parsed.hpp"
#include "grammar/syntax.hpp"
#include "support/resources.hpp"

namespace sinew::frontend {

using support::Code;

std::string stdlib_dir(const CompileOptions& options) {
  return options.stdlib_path.empty() ? support::resource_dir(support::Resource::stdlib)
                                     : options.stdlib_path;
}

std::string read_error_reason(int error_number) {
  return error_number == 0 ? std::string() : std::string(": ") + std::strerror(error_number);
}

std::optional<support::FileId> load_source(const std::string& path, support::SourceManager& sm,
                                           support::DiagnosticEngine& diags) {
  support::LoadError error = support::LoadError::none;
  support::FileId file = sm.load(path, &error);
  switch (error) {
    case support::LoadError::none:
      break;
    case support::LoadError::not_found:
      diags.emit_global(Code::file_not_found, "cannot open `" + path + "`: no such file");
      return std::nullopt;
    case support::LoadError::is_directory:
      diags.emit_global(Code::file_is_directory, "`" + path + "` is a directory, not a model file");
      return std::nullopt;
    case support::LoadError::unreadable:
      diags.emit_global(Code::file_unreadable,
                        "cannot read `" + path + "`" + read_error_reason(sm.last_load_errno()));
      return std::nullopt;
    case support::LoadError::too_large:
      diags.emit_global(Code::file_too_large, "`" + path + "` is larger than 256 MiB");
      return std::nullopt;
  }
  if (!file.valid()) {
    diags.emit_global(Code::file_unreadable, "cannot read `" + path + "`");
    return std::nullopt;
  }
  return file;
}

std::optional<ir::Model> compile_file(const std::string& path, support::SourceManager& sm,
                                      support::DiagnosticEngine& diags,
                                      const CompileOptions& options) {
  std::optional<support::FileId> file = load_source(path, sm, diags);
  if (!file) return std::nullopt;
  return compile(*file, sm, diags, options);
}

namespace {

// Elaborates and lowers `tree` (of `file`), parsing it first when it is null.
std::optional<ir::Model> compile_tree(support::FileId file, const syntax::File* tree,
                                      support::SourceManager& sm, support::DiagnosticEngine& diags,
                                      const CompileOptions& options) {
  // Only this compilation's errors count: `check a b` compiles b after a's errors.
  const size_t errors_before = diags.error_count();
  try {
    ir::Model model;
    model.source = sm.file(file).path();
    syntax::File parsed;
    if (!tree) {
      grammar::parse(file, sm, diags, parsed);
      tree = &parsed;
    }
    Lowerer lower(sm, diags, options, model);
    lower.lower_file(*tree);
    lower.finish();
    if (diags.error_count() > errors_before) return std::nullopt;
    return model;
  } catch (const std::bad_alloc&) {
    diags.emit_global(Code::internal_error, "out of memory while compiling");
  } catch (const std::exception& e) {
    diags.emit_global(Code::internal_error, std::string("internal error: ") + e.what());
  }
  return std::nullopt;
}

}  // namespace

std::optional<ir::Model> compile(support::FileId file, support::SourceManager& sm,
                                 support::DiagnosticEngine& diags, const CompileOptions& options) {
  return compile_tree(file, nullptr, sm, diags, options);
}

std::shared_ptr<const ParsedFile> parse_file(const std::string& path, support::FileId id) {
  if (path == "-") return nullptr;  // stdin is read once, by the usual path
  support::SourceManager sm;
  for (int32_t i = 0; i < id.value; ++i) sm.add("", "");  // stand-ins for the caller's buffers
  support::LoadError error = support::LoadError::none;
  const support::FileId file = sm.load(path, &error);
  if (error != support::LoadError::none || file.value != id.value) return nullptr;
  support::DiagnosticEngine diags(sm);
  auto tree = std::make_shared<syntax::File>();
  try {
    grammar::parse(file, sm, diags, *tree);
  } catch (const std::exception&) {
    return nullptr;  // the usual compile reports it
  }
  if (!diags.diagnostics().empty()) return nullptr;
  auto out = std::make_shared<ParsedFile>();
  out->path = sm.file(file).path();
  out->text = std::string(sm.file(file).text());
  out->had_bom = sm.file(file).had_bom();
  out->id = id;
  out->tree = std::move(tree);
  return out;
}

std::optional<ir::Model> compile_parsed(const ParsedFile& parsed, support::SourceManager& sm,
                                        support::DiagnosticEngine& diags,
                                        const CompileOptions& options) {
  // The kept spans name parsed.id: any other number of buffers before it, or the file already
  // held (load() would return that one), and the usual path is the correct one.
  // A byte-order mark is rare enough to take the usual path too (it is a flag on the file).
  if (sm.size() != static_cast<size_t>(parsed.id.value) || sm.find(parsed.path) || parsed.had_bom)
    return compile_file(parsed.path, sm, diags, options);
  const support::FileId file = sm.add(parsed.path, parsed.text);
  return compile_tree(file, parsed.tree.get(), sm, diags, options);
}

}  // namespace sinew::frontend
