// The independent check of a solved state (internal to runtime/; docs/physics.md, "What
// converged means"). A solver's own bookkeeping (its residual, its floor, its corrected
// tensions) is not trusted: the forces are recomputed from the final positions in a fresh
// workspace, and the result is converged only if
//   1. statics: the reported tensions, at the reported geometry, balance every free
//      coordinate within the tolerance, or within the rounding of the forces that meet there
//      (summation and direction rounding only: no stiffness term) — or, where that fails,
//      within the floor with the laws' rounding (|dT/dl| times the rounding of the
//      length) when, at every node whose residual needs it, that floor is below
//      kLawFloorRelative of the largest force that meets there;
//   2. the laws: every reported tension is its law's tension at the reported length, within
//      what the positions resolve (the law's change within the rounding of the length, either
//      side: |dT/dl| times it, or more at a kink such as a tension-only law's rest length);
//   3. contact: no contact node sits inside its surface by more than the position rounding.
#pragma once
#include <string>

#include "runtime/packed.hpp"
#include "runtime/state.hpp"

namespace sinew::runtime {

/// The largest floor with the laws' rounding that is accepted, relative to the largest force
/// that meets at its node (far below printed digits; a near-rigid bone's floor is of the
/// order of its tension).
inline constexpr double kLawFloorRelative = 1e-7;

struct EquilibriumCheck {
  enum class Failure { none, non_finite, law, contact, statics };
  bool ok = false;
  Failure failure = Failure::none;
  int32_t element = -1;       ///< Failure::law: the element whose tension is not its law's
  double residual = 0;        ///< N: the largest recomputed residual (reported tensions)
  int32_t node = -1;          ///< where it is, or the node / an end of the element that failed
  double floor = 0;           ///< N: > 0 when accepted within the rounding floor at `node`
  bool through_laws = false;  ///< accepted only within the floor with the laws' rounding
  std::string why;  ///< when !ok: what failed, by how much (names the element / node last)
};

/// Checks `solved` (an evaluated state of `model`, possibly with corrected tensions) against
/// `tolerance` (N). Everything is recomputed from solved.q in `scratch` (a workspace sized for
/// `model`, whatever it holds), or in one allocated here when it is null. Costs about one
/// evaluation.
EquilibriumCheck check_equilibrium(const Model& model, const Workspace& solved, double tolerance,
                                   Workspace* scratch = nullptr);

}  // namespace sinew::runtime
