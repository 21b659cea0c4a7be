// sinew::compile_file / compile_string and sinew::Model: the engine's pipeline (parse the
// overrides and -W flags, compile, verify, lint) behind the public API.
#include <fmt/format.h>

#include <algorithm>

#include "engine/api_internal.hpp"
#include "engine/pipeline.hpp"
#include "engine/sensitivity_params.hpp"
#include "engine/warning_flags.hpp"
#include "ir/print.hpp"
#include "lint/lint.hpp"

namespace sinew {
namespace {

engine::CommonOptions common_options(const CompileOptions& options) {
  engine::CommonOptions out;
  for (const auto& [name, value] : options.params) out.sets.push_back(name + "=" + value);
  for (const auto& [name, value] : options.variants) out.variants.push_back(name + "=" + value);
  out.warning_flags = options.warnings;
  out.expansion_limit = options.expansion_limit;
  out.memory_limit_mib = options.memory_limit_mib;
  return out;
}

std::optional<ir::Model> compile_in(const CompileSource& source, engine::Session& session) {
  const engine::CommonOptions common = common_options(source.options);
  auto options = engine::command_options(common, session);
  if (!options) return std::nullopt;
  options->import_paths = source.options.import_paths;
  std::optional<ir::Model> model;
  if (source.path) {
    model = engine::compile_and_verify(*source.path, *options, session);
  } else {
    support::FileId file = session.sources().add(source.name, source.text);
    model = engine::compile_and_verify(file, *options, session);
  }
  if (model && source.options.lint)
    lint::run(*model, session.diags(), engine::lint_options(*options));
  if (session.diags().has_errors()) return std::nullopt;
  return model;
}

std::vector<NodeInfo> node_infos(const ir::Model& m) {
  std::vector<NodeInfo> out;
  out.reserve(m.nodes.size());
  for (const ir::Node& n : m.nodes)
    out.push_back({n.name, std::string(ir::to_string(n.kind)), n.position});
  return out;
}

std::vector<ElementInfo> element_infos(const ir::Model& m) {
  std::vector<ElementInfo> out;
  out.reserve(m.elements.size());
  for (const ir::Element& e : m.elements) {
    ElementInfo info{e.name,
                     std::string(ir::to_string(e.kind)),
                     std::string(ir::to_string(e.law.kind)),
                     {},
                     e.rest_length,
                     e.modulus,
                     e.radius};
    for (ir::NodeId id : e.path) info.path.push_back(m.node(id).name);
    out.push_back(std::move(info));
  }
  return out;
}

}  // namespace

Compilation compile_source(const CompileSource& source) {
  auto session = std::make_shared<engine::Session>();
  std::optional<ir::Model> model = compile_in(source, *session);
  Compilation out;
  out.diagnostics = snapshot(session, session->diags());
  if (!model) return out;
  auto impl = std::make_unique<Model::Impl>();
  impl->session = session;
  impl->nodes = node_infos(*model);
  impl->elements = element_infos(*model);
  impl->ir = std::move(*model);
  impl->source = source;
  impl->diagnostics = out.diagnostics;
  out.model = std::make_shared<const Model>(std::move(impl));
  return out;
}

Compilation compile_file(const std::string& path, const CompileOptions& options) {
  return compile_source({path, {}, {}, options});
}

Compilation compile_string(const std::string& text, const std::string& name,
                           const CompileOptions& options) {
  return compile_source({std::nullopt, text, name, options});
}

Model::Model(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Model::~Model() = default;

const std::vector<NodeInfo>& Model::nodes() const { return impl_->nodes; }
const std::vector<ElementInfo>& Model::elements() const { return impl_->elements; }
const Diagnostics& Model::diagnostics() const { return impl_->diagnostics; }

std::vector<std::string> Model::cases() const {
  std::vector<std::string> out;
  for (const ir::LoadCase& c : impl_->ir.cases) out.push_back(c.name);
  return out;
}

std::vector<ParamInfo> Model::params() const {
  std::vector<ParamInfo> out;
  for (const ir::Param& p : impl_->ir.params) out.push_back({p.name, p.value, p.unit});
  return out;
}

std::map<std::string, std::string> Model::variants() const {
  std::map<std::string, std::string> out;
  for (const ir::Variant& v : impl_->ir.variants) out[v.name] = v.chosen;
  return out;
}

std::string Model::ir_text() const { return ir::print(impl_->ir, false); }

std::optional<ir::CaseId> find_case(const ir::Model& model, const std::string& name) {
  if (name.empty()) {
    if (model.cases.empty()) return std::nullopt;
    return ir::CaseId(0);
  }
  for (size_t i = 0; i < model.cases.size(); ++i)
    if (model.cases[i].name == name) return ir::CaseId(static_cast<int32_t>(i));
  if (model.cases.empty() && name == "default") return std::nullopt;
  std::vector<std::string> names;
  for (const ir::LoadCase& c : model.cases) names.push_back(c.name);
  std::string msg = fmt::format("`{}` has no case `{}`", model.source, name);
  if (auto guess = support::closest_name(name, names))
    msg += fmt::format(" (did you mean `{}`?)", *guess);
  else
    msg += names.empty() ? " (it has no cases: solve \"default\")"
                         : fmt::format(" (its cases: {})", fmt::join(names, ", "));
  throw Error(msg);
}

runtime::SolverOptions runtime_options(const SolveOptions& options) {
  if (options.solver != "newton" && options.solver != "relax")
    throw Error(fmt::format("unknown solver `{}` (newton or relax)", options.solver));
  if (!(options.tolerance > 0) || !(options.threshold > 0) || options.max_iterations < 0)
    throw Error("tolerance and threshold must be positive, max_iterations >= 0");
  runtime::SolverOptions out;
  out.solver = options.solver == "relax" ? runtime::SolverKind::relax : runtime::SolverKind::newton;
  out.tolerance = options.tolerance;
  out.threshold = options.threshold;
  out.max_iterations = options.max_iterations;
  return out;
}

namespace {

/// The model compiled again from its source with one param changed (the sensitivities').
engine::Recompile recompiler(const CompileSource& source) {
  return [source](const std::string& name, const std::string& text,
                  std::string& why) -> std::optional<ir::Model> {
    CompileSource again = source;
    again.options.lint = false;
    again.options.params[name] = text;
    Compilation c = compile_source(again);
    if (!c) {
      why = "the model does not compile with " + name + "=" + text;
      return std::nullopt;
    }
    return c.model->impl().ir;
  };
}

}  // namespace

Result Model::solve(const SolveOptions& options) const {
  const std::optional<ir::CaseId> which = find_case(impl_->ir, options.case_name);
  const runtime::SolverOptions solver = runtime_options(options);
  runtime::CaseResult result = runtime::solve_case(impl_->ir, which, solver);
  if (options.sensitivities)
    result.sensitivities =
        engine::case_sensitivities(impl_->ir, which, result, recompiler(impl_->source));
  return to_result(*impl_, result, solver, options.joint_mechanics);
}

std::vector<Result> Model::solve_all(const SolveOptions& options) const {
  std::vector<Result> out;
  if (impl_->ir.cases.empty()) {
    out.push_back(solve(options));
    return out;
  }
  for (const ir::LoadCase& c : impl_->ir.cases) {
    SolveOptions one = options;
    one.case_name = c.name;
    out.push_back(solve(one));
  }
  return out;
}

}  // namespace sinew
