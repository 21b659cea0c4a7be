// After a converged solve: is the equilibrium stable (docs/physics.md, "Stability")? Internal
// to runtime/.
#pragma once
#include "runtime/packed.hpp"
#include "runtime/solve.hpp"
#include "runtime/state.hpp"

namespace sinew::runtime {

/// How much of the stiffnesses a direction involves, z^T |H| z, its energy must fall by,
/// -z^T H z, to count as unstable: rounding (1e-16 of it) never does, and neither do the
/// near-slack strands and kinks of the models that are stable.
inline constexpr double kUnstableRelative = 1e-6;
/// And its stiffness (N/mm) must be below -kUnstableFloor times the largest diagonal entry of
/// the Hessian: a neutral direction (a symmetry) reads as rounding, not as a saddle. Below this
/// floor an instability is not resolved (with 1e25 Pa bones, about 1e5 N/mm).
inline constexpr double kUnstableFloor = 1e-10;

/// When `report` says converged: the full Hessian of the potential energy at `ws`
/// (NewtonSolver::full_hessian_at: the geometric stiffness T / l (I - u u^T) of every element,
/// negative in compression; wraps as newton models them, active contacts as their normal penalty
/// without the curvature softening -N / d: a node sliding off a convex surface is not reported),
/// with the nodes that carry no force (|T| <= `zero_tension` N, unloaded.hpp) held, is factorised
/// by LDL^T. A negative pivot whose direction z (L^T z = e_k, so z^T H z = D_k) clearly lowers the
/// energy, z^T H z < -kUnstableRelative z^T |H| z, makes the report `unstable`: `worst_node` and
/// `free_direction` are the node that moves most along z and its direction, `detail` the
/// stiffness along it (N/mm). Builds one set-up and factorises once; else changes nothing.
void check_stability(const Model& model, const Workspace& ws, double zero_tension,
                     SolveReport& report);

}  // namespace sinew::runtime
