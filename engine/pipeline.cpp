#include "engine/pipeline.hpp"

#include <fmt/format.h>

#include "engine/parsed_pipeline.hpp"
#include "engine/solve_report.hpp"
#include "engine/surface_report.hpp"
#include "engine/warning_flags.hpp"
#include "ir/verify.hpp"

namespace sinew::engine {
namespace {

std::optional<frontend::Override> parse_override(const std::string& option, const std::string& text,
                                                 Session& session) {
  std::string shown = fmt::format("{} {}", option, text);
  support::Span span = session.add_command_line(shown);
  span.begin = static_cast<uint32_t>(option.size() + 1);
  size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    session.diags()
        .emit(support::Code::bad_option_value, span,
              fmt::format("`{}` expects NAME=VALUE, got `{}`", option, text),
              eq == 0 ? "no name before `=`" : "no `=`")
        .help(fmt::format("write e.g. `{} {}`", option,
                          option == "--set" ? "length=40mm" : "topology=rhombus"));
    return std::nullopt;
  }
  return frontend::Override{text.substr(0, eq), text.substr(eq + 1), span};
}

}  // namespace

std::optional<frontend::CompileOptions> command_options(const CommonOptions& options,
                                                        Session& session) {
  auto policy = parse_warning_flags(options.warning_flags, session);
  auto compile = compile_options(options, session);
  if (!policy || !compile) return std::nullopt;
  session.diags().set_policy(*policy);
  return compile;
}

std::optional<frontend::CompileOptions> compile_options(const CommonOptions& options,
                                                        Session& session) {
  frontend::CompileOptions out;
  out.expansion_limit = options.expansion_limit;
  out.memory_limit = options.memory_limit_mib << 20;
  bool ok = true;
  for (const auto& s : options.sets) {
    if (auto o = parse_override("--set", s, session))
      out.sets.push_back(*o);
    else
      ok = false;
  }
  for (const auto& v : options.variants) {
    if (auto o = parse_override("--variant", v, session))
      out.variants.push_back(*o);
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return out;
}

namespace {

/// `compiled` (the frontend's answer) when this compile reported no error of its own (errors
/// of earlier files, `check FILE...`, must not stop it) and the IR verifies; else nullopt.
std::optional<ir::Model> verified(std::optional<ir::Model> compiled, size_t errors_before,
                                  Session& session) {
  if (!compiled || session.diags().error_count() > errors_before) return std::nullopt;
  if (!ir::verify(*compiled, session.diags())) return std::nullopt;
  return compiled;
}

}  // namespace

std::optional<ir::Model> compile_and_verify(const std::string& path,
                                            const frontend::CompileOptions& options,
                                            Session& session) {
  const size_t errors_before = session.diags().error_count();
  return verified(frontend::compile_file(path, session.sources(), session.diags(), options),
                  errors_before, session);
}

std::optional<ir::Model> compile_and_verify(support::FileId file,
                                            const frontend::CompileOptions& options,
                                            Session& session) {
  const size_t errors_before = session.diags().error_count();
  return verified(frontend::compile(file, session.sources(), session.diags(), options),
                  errors_before, session);
}

std::optional<ir::Model> compile_and_verify(const frontend::ParsedFile& parsed,
                                            const frontend::CompileOptions& options,
                                            Session& session) {
  const size_t errors_before = session.diags().error_count();
  return verified(frontend::compile_parsed(parsed, session.sources(), session.diags(), options),
                  errors_before, session);
}

void report_result(const ir::Model& model, const runtime::CaseResult& result,
                   const runtime::SolverOptions& options, support::DiagnosticEngine& diags) {
  report_unsolved(model, result, options, diags);
  report_surfaces(model, result, diags);
}

runtime::CaseResult solve_and_report(const ir::Model& model, std::optional<ir::CaseId> which,
                                     const runtime::SolverOptions& options,
                                     support::DiagnosticEngine& diags) {
  runtime::CaseResult result = runtime::solve_case(model, which, options);
  if (result.name.empty()) result.name = which ? model.cases[which->index()].name : "default";
  report_result(model, result, options, diags);
  return result;
}

lint::Options lint_options(const frontend::CompileOptions& options) {
  lint::Options out;
  if (std::string dir = frontend::stdlib_dir(options); !dir.empty())
    out.library_dirs.push_back(std::move(dir));
  return out;
}

runtime::SolverOptions solver_options(const CommonOptions& options, const std::string& solver) {
  runtime::SolverOptions out;
  out.solver = solver == "relax" ? runtime::SolverKind::relax : runtime::SolverKind::newton;
  out.threshold = options.threshold;
  out.tolerance = options.tolerance;
  out.under_relaxation = options.under_relaxation;
  out.max_iterations = options.max_iterations;
  return out;
}

}  // namespace sinew::engine
