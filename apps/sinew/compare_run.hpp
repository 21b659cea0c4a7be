// Solving a compiled model for the cases of a reference table. Used by `sinew compare` and by
// the studies' tests (test/extensor).
// Units: N, mm.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "apps/sinew/compare_table.hpp"
#include "ir/model.hpp"
#include "runtime/solve.hpp"

namespace sinew::cli::compare {

/// The element of `model` that a reference name denotes: the name itself, else the one on
/// side `side` of a mirrored pair (`radial.AF`, `AF.radial`, `AF_radial`, `AF[radial]`).
std::optional<ir::ElementId> find_element(const ir::Model& model, const std::string& name,
                                          const std::string& side);

/// The load case named `case_name` of `model`; when the model has none of that name, one made
/// from the reference's `inputs` text ("EC=25 DI=25 PI=25": force of each named muscle, N)
/// and appended to `model.cases`. `missing` receives the muscle names the model lacks.
std::optional<ir::CaseId> case_for(ir::Model& model, const std::string& case_name,
                                   const std::string& inputs, const std::string& side,
                                   std::vector<std::string>& missing, bool& synthesized);

/// One model solved in every case of the reference.
struct ModelRun {
  ir::Model model;
  std::vector<runtime::CaseResult> results;  ///< one per case solved
  std::map<std::string, size_t> by_case;     ///< reference case name -> index in `results`
  std::vector<std::string> missing;          ///< names the model lacks (elements, muscles)
  bool synthesized_cases = false;            ///< some cases came from the reference's inputs
  std::string side = "radial";

  /// Tension (N) of `name` in case `case_name`; nullopt if absent or not converged.
  std::optional<double> tension(const std::string& case_name, const std::string& name) const;
  bool all_converged() const;
};

/// The largest difference between an element and its MIRROR image in one solved case: the
/// table reports one side, so it is only the network's answer if the other side agrees.
struct Asymmetry {
  std::string case_name, element, image;
  double difference = 0;  ///< N, |T(element) - T(image)|
};
/// Per converged case of `run` with mirrored elements, the most asymmetric pair.
std::vector<Asymmetry> asymmetries(const ModelRun& run);

/// Solves `model` in every case named by `reference` (each case once).
ModelRun solve_reference_cases(ir::Model model, const std::vector<ReferenceRow>& reference,
                               const runtime::SolverOptions& options, const std::string& side);

/// The table of two runs against the reference; rows whose element a model lacks are kept with
/// an empty value, and the name is added to that run's `missing`.
Table compare_runs(const std::vector<ReferenceRow>& reference, ModelRun& model1, ModelRun& model2);

}  // namespace sinew::cli::compare
