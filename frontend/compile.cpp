// compile_file / compile: load, parse, elaborate, lower. Nothing here throws: every user
// mistake is a diagnostic, and an internal failure becomes E0009.
#include "frontend/compile.hpp"

#include <cstring>
#include <exception>

#include "frontend/lower.hpp"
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

std::optional<ir::Model> compile(support::FileId file, support::SourceManager& sm,
                                 support::DiagnosticEngine& diags, const CompileOptions& options) {
  // Only this compilation's errors count: `check a b` compiles b after a's errors.
  const size_t errors_before = diags.error_count();
  try {
    ir::Model model;
    model.source = sm.file(file).path();
    syntax::File tree;
    grammar::parse(file, sm, diags, tree);
    Lowerer lower(sm, diags, options, model);
    lower.lower_file(tree);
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

}  // namespace sinew::frontend
