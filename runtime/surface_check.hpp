// After a solve: what the final geometry says about strands and the surfaces they meet
// (docs/physics.md, "Checks on the solved geometry"). Bones are not strands: not checked.
#pragma once
#include <vector>

#include "ir/model.hpp"
#include "runtime/packed.hpp"
#include "runtime/solve.hpp"
#include "runtime/state.hpp"

namespace sinew::runtime {

/// Tolerance (mm) below which a depth inside a surface of radius r counts as touching: the
/// geometry's rounding, relative to the radius.
inline double surface_tolerance(double r) { return 1e-6 + 1e-6 * r; }

/// end_inside for every wrapped segment with an end inside its surface; pass_through for every
/// (strand segment, surface it does not wrap, or wraps but did not touch) whose straight parts
/// run deeper than surface_tolerance inside (the deepest part of that segment). Uses ws as
/// last evaluated.
std::vector<SurfaceFinding> check_surfaces(const ir::Model& ir_model, const Model& model,
                                           const Workspace& ws);

}  // namespace sinew::runtime
