// Solving a model for a reference table's cases.
#include "apps/sinew/compare_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sinew::cli::compare {
namespace {

std::vector<std::string> spellings(const std::string& name, const std::string& side) {
  return {name, side + "." + name, name + "." + side, name + "_" + side, name + "[" + side + "]"};
}

}  // namespace

std::optional<ir::ElementId> find_element(const ir::Model& model, const std::string& name,
                                          const std::string& side) {
  for (const std::string& s : spellings(name, side))
    if (auto id = model.find_element(s)) return id;
  return std::nullopt;
}

std::optional<ir::CaseId> case_for(ir::Model& model, const std::string& case_name,
                                   const std::string& inputs, const std::string& side,
                                   std::vector<std::string>& missing, bool& synthesized) {
  for (size_t i = 0; i < model.cases.size(); ++i)
    if (model.cases[i].name == case_name) return ir::CaseId(static_cast<int32_t>(i));
  auto forces = parse_inputs(inputs);
  if (!forces) return std::nullopt;
  ir::LoadCase c;
  c.name = case_name;
  for (const auto& [muscle, force] : *forces) {
    auto id = find_element(model, muscle, side);
    if (!id) {
      missing.push_back(muscle);
      continue;
    }
    ir::MuscleSetting m;
    m.element = *id;
    m.force = force;
    c.muscles.push_back(m);
  }
  c.prov = ir::ProvId(static_cast<int32_t>(model.provenance.size()));
  model.provenance.emplace_back();
  model.cases.push_back(std::move(c));
  synthesized = true;
  return ir::CaseId(static_cast<int32_t>(model.cases.size() - 1));
}

std::optional<double> ModelRun::tension(const std::string& case_name,
                                        const std::string& name) const {
  auto it = by_case.find(case_name);
  if (it == by_case.end()) return std::nullopt;
  const runtime::CaseResult& r = results[it->second];
  if (!r.report.converged()) return std::nullopt;
  auto id = find_element(model, name, side);
  if (!id || id->index() >= r.elements.size()) return std::nullopt;
  return r.elements[id->index()].tension;
}

bool ModelRun::all_converged() const {
  return std::all_of(results.begin(), results.end(),
                     [](const auto& r) { return r.report.converged(); });
}

std::vector<Asymmetry> asymmetries(const ModelRun& run) {
  std::vector<Asymmetry> out;
  for (const auto& [case_name, index] : run.by_case) {
    const runtime::CaseResult& r = run.results[index];
    if (!r.report.converged()) continue;
    std::optional<Asymmetry> worst;
    for (const ir::Mirror& mirror : run.model.mirrors)
      for (const auto& [a, b] : mirror.elements) {
        if (a.index() >= r.elements.size() || b.index() >= r.elements.size()) continue;
        double d = std::abs(r.elements[a.index()].tension - r.elements[b.index()].tension);
        if (!worst || d > worst->difference)
          worst = Asymmetry{case_name, run.model.elements[a.index()].name,
                            run.model.elements[b.index()].name, d};
      }
    if (worst) out.push_back(*worst);
  }
  return out;
}

ModelRun solve_reference_cases(ir::Model model, const std::vector<ReferenceRow>& reference,
                               const runtime::SolverOptions& options, const std::string& side) {
  ModelRun run;
  run.side = side;
  run.model = std::move(model);
  for (const ReferenceRow& ref : reference) {
    if (run.by_case.count(ref.case_name)) continue;
    auto id =
        case_for(run.model, ref.case_name, ref.inputs, side, run.missing, run.synthesized_cases);
    if (!id) {
      run.missing.push_back("case " + ref.case_name);
      continue;
    }
    run.by_case[ref.case_name] = run.results.size();
    run.results.push_back(runtime::solve_case(run.model, id, options));
    run.results.back().name = ref.case_name;
  }
  return run;
}

Table compare_runs(const std::vector<ReferenceRow>& reference, ModelRun& model1, ModelRun& model2) {
  for (const ReferenceRow& ref : reference) {
    auto [n1, n2] = element_names(ref.element);
    if (!find_element(model1.model, n1, model1.side)) model1.missing.push_back(n1);
    if (!find_element(model2.model, n2, model2.side)) model2.missing.push_back(n2);
  }
  for (ModelRun* r : {&model1, &model2}) {
    std::sort(r->missing.begin(), r->missing.end());
    r->missing.erase(std::unique(r->missing.begin(), r->missing.end()), r->missing.end());
  }
  return build(
      reference, [&](const auto& c, const auto& n) { return model1.tension(c, n); },
      [&](const auto& c, const auto& n) { return model2.tension(c, n); });
}

}  // namespace sinew::cli::compare
