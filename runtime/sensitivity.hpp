// Exact sensitivities at an equilibrium by the implicit function theorem (docs/physics.md,
// "Sensitivities"): with z = (q, N) the coordinates and each active contact's normal force,
// r(z, p) the residual (the generalized forces, then each active contact's gap) and y(z, p)
// the outputs (tensions N, positions mm, reactions N), r(z*, p) = 0 gives
//   dz/dp = -(dr/dz)^-1 dr/dp,   dy/dp = dy/dz dz/dp + dy/dp|_z.
// dr/dz is factorised once (dense LU); each parameter costs one solve. Every partial is a
// central difference of the exact residual at the fixed equilibrium (never a re-solve): the
// residual is smooth there at the fixed active set, and the inputs (loads, forces, moduli)
// enter it linearly, so the differences are exact to rounding for them and to ~1e-10
// relative for params. The active set (slack strands, contacts) is the equilibrium's; at a
// switch the derivative is one-sided and none is given (SensitivityReport::note says why).
#pragma once
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "ir/model.hpp"
#include "runtime/packed.hpp"
#include "runtime/solve.hpp"

namespace sinew::runtime {

/// One parameter to differentiate by.
struct SensitivityParameter {
  std::string name;  ///< "t_A", "force:EC", "modulus:AC", "load:H.y"
  std::string unit;  ///< its internal unit: "mm", "N", "N/mm^2", "rad", "" (a pure number)
  double value = 0;  ///< its value, in `unit`
  double step = 0;   ///< the central difference's step, in `unit` (> 0)
  /// The residual and the outputs are affine in it at a fixed state (loads, muscle forces,
  /// moduli): one forward difference is exact to rounding, half the evaluations.
  bool linear = false;
  /// Sets `out` (a copy of the case's packed model on entry) to the case with the parameter
  /// at value + delta. Returns an empty string, or why it cannot (a param whose model does
  /// not compile there, or whose network changes shape).
  std::function<std::string(double delta, Model& out)> perturb;
};

/// The inputs of every case: each force-source muscle's force (force:NAME, N), each modulus
/// of a law that has one (modulus:NAME, N/mm^2, elements whose EA comes from E pi r^2) and
/// each component of each node's point load (load:NODE.x, N).
std::vector<SensitivityParameter> input_parameters(const ir::Model& ir_model, const Model& model);

/// Why there are no derivatives at the solved `result` of `model`, or empty: not converged,
/// unloaded nodes (their positions are undetermined).
std::string sensitivity_precondition(const CaseResult& result);

/// Every output (every element's tension, every node's position, every reaction the result
/// reports) against every parameter, at the equilibrium `result` of `model` (lowered from
/// `ir_model`). Precondition: `result` was solved from `model`.
SensitivityReport sensitivities(const ir::Model& ir_model, const Model& model,
                                const CaseResult& result,
                                std::span<const SensitivityParameter> params);

}  // namespace sinew::runtime
