// sinew::Solver: a runtime::KeptSolver for one case, changed through names. Every change is
// recorded so that set_param (a new compile of the same network) can replay it.
#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "engine/api_internal.hpp"
#include "runtime/kept.hpp"

namespace sinew {

struct Solver::Impl {
  std::shared_ptr<const Model> model;  ///< the model the kept solver's IR belongs to
  SolveOptions options;
  runtime::SolverOptions solver;
  std::optional<ir::CaseId> which;
  std::unique_ptr<runtime::KeptSolver> kept;
  std::map<std::string, std::string> params;  ///< set_param values so far
  std::vector<std::function<void(runtime::Model&)>> changes;

  const ir::Model& ir() const { return model->impl().ir; }

  void apply(std::function<void(runtime::Model&)> change) {
    change(kept->model());
    changes.push_back(std::move(change));
  }

  size_t node(const std::string& name) const {
    if (auto id = ir().find_node(name)) return id->index();
    std::vector<std::string> names;
    for (const ir::Node& n : ir().nodes) names.push_back(n.name);
    throw Error(fmt::format("the model has no node `{}`{}", name, hint(name, names)));
  }
  size_t element(const std::string& name) const {
    if (auto id = ir().find_element(name)) return id->index();
    std::vector<std::string> names;
    for (const ir::Element& e : ir().elements) names.push_back(e.name);
    throw Error(fmt::format("the model has no element `{}`{}", name, hint(name, names)));
  }
  size_t element_with(const std::string& name, ir::LawKind kind, const char* setting) const {
    const size_t e = element(name);
    const ir::LawKind has = ir().elements[e].law.kind;
    if (has != kind)
      throw Error(fmt::format("`{}` has law {}: only a {} element takes {} {}", name,
                              ir::to_string(has), ir::to_string(kind),
                              std::string_view("aeiou").find(setting[0]) == std::string_view::npos
                                  ? "a"
                                  : "an",
                              setting));
    return e;
  }
  static std::string hint(const std::string& name, const std::vector<std::string>& names) {
    auto guess = support::closest_name(name, names);
    return guess ? fmt::format(" (did you mean `{}`?)", *guess) : std::string();
  }
};

namespace {

void require_finite(double x, const char* what) {
  if (!std::isfinite(x)) throw Error(fmt::format("{} must be finite", what));
}

}  // namespace

Solver::Solver(std::shared_ptr<const Model> model, const SolveOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (!model) throw Error("Solver needs a model (the compile reported errors?)");
  impl_->model = std::move(model);
  impl_->options = options;
  impl_->solver = runtime_options(options);
  impl_->which = find_case(impl_->ir(), options.case_name);
  impl_->kept = std::make_unique<runtime::KeptSolver>(impl_->ir(), impl_->which, impl_->solver);
}

Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;

void Solver::set_load(const std::string& node, const Vec3& force) {
  for (double f : force) require_finite(f, "a load");
  const auto i = static_cast<Eigen::Index>(impl_->node(node));
  impl_->apply(
      [=](runtime::Model& m) { m.load.col(i) = Eigen::Vector3d(force[0], force[1], force[2]); });
}

void Solver::set_force(const std::string& muscle, double newtons) {
  require_finite(newtons, "a force");
  const size_t e = impl_->element_with(muscle, ir::LawKind::force_source, "force");
  impl_->apply([=](runtime::Model& m) { m.laws[e].force = newtons; });
}

void Solver::set_length(const std::string& muscle, double mm) {
  if (!(mm > 0) || !std::isfinite(mm)) throw Error("a muscle's length must be positive, mm");
  const size_t e = impl_->element_with(muscle, ir::LawKind::length_actuator, "length");
  impl_->apply([=](runtime::Model& m) { m.laws[e].rest_length = mm; });
}

void Solver::set_activation(const std::string& muscle, double activation) {
  if (!(activation >= 0 && activation <= 1)) throw Error("an activation is between 0 and 1");
  const size_t e = impl_->element_with(muscle, ir::LawKind::hill, "activation");
  impl_->apply([=](runtime::Model& m) { m.laws[e].activation = activation; });
}

void Solver::set_rest_length(const std::string& element, double mm) {
  if (!(mm > 0) || !std::isfinite(mm)) throw Error("a rest length must be positive, mm");
  const size_t e = impl_->element(element);
  impl_->apply([=](runtime::Model& m) { m.laws[e].rest_length = mm; });
}

void Solver::set_modulus(const std::string& element, double n_per_mm2) {
  if (!(n_per_mm2 > 0) || !std::isfinite(n_per_mm2))
    throw Error("a modulus must be positive, N/mm^2");
  const size_t e = impl_->element(element);
  const ir::Element& el = impl_->ir().elements[e];
  using K = ir::LawKind;
  const K k = el.law.kind;
  if (k != K::linear && k != K::tension_linear && k != K::toe_linear && k != K::length_actuator)
    throw Error(fmt::format("`{}` has law {}, which has no modulus", element, ir::to_string(k)));
  const double ea = n_per_mm2 * std::numbers::pi * el.radius * el.radius;
  impl_->apply([=](runtime::Model& m) {
    m.laws[e].ea = ea;
    m.nominal_ea[e] = ea;
  });
}

void Solver::set_position(const std::string& grounded_node, const Vec3& mm) {
  for (double x : mm) require_finite(x, "a position");
  const size_t i = impl_->node(grounded_node);
  if (impl_->ir().nodes[i].kind != ir::NodeKind::grounded)
    throw Error(fmt::format("`{}` is {}: only a grounded node can be moved", grounded_node,
                            ir::to_string(impl_->ir().nodes[i].kind)));
  const auto c = static_cast<Eigen::Index>(i);
  impl_->apply([=](runtime::Model& m) { m.start.col(c) = Eigen::Vector3d(mm[0], mm[1], mm[2]); });
}

void Solver::set_param(const std::string& name, const std::string& value_text) {
  CompileSource source = impl_->model->impl().source;
  source.options.lint = false;
  for (const auto& [k, v] : impl_->params) source.options.params[k] = v;
  source.options.params[name] = value_text;
  Compilation again = compile_source(source);
  if (!again)
    throw Error("set_param: the model does not compile with " + name + "=" + value_text + ":\n" +
                again.diagnostics.text());
  if (!impl_->kept->rebase(again.model->impl().ir))
    throw Error(
        fmt::format("set_param: {}={} changes the network's shape (nodes, elements, "
                    "paths or wraps); compile a new model instead",
                    name, value_text));
  impl_->model = again.model;
  impl_->params[name] = value_text;
  for (const auto& change : impl_->changes) change(impl_->kept->model());
}

void Solver::reset() {
  impl_->kept->reset();
  impl_->changes.clear();
}

Result Solver::solve() {
  return to_result(impl_->model->impl(), impl_->kept->solve(impl_->options.warm_start),
                   impl_->solver, impl_->options.joint_mechanics);
}

int Solver::warm_solves() const { return impl_->kept->warm_solves(); }
int Solver::cold_solves() const { return impl_->kept->cold_solves(); }

}  // namespace sinew
