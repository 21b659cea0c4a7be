// After a solve: what the final geometry says about strands and the surfaces they meet
// (docs/physics.md, "Checks on the solved geometry"). Bones are not strands: not checked.
#pragma once
#include <vector>

#include "geometry/wrap.hpp"
#include "ir/model.hpp"
#include "runtime/packed.hpp"
#include "runtime/solve.hpp"
#include "runtime/state.hpp"

namespace sinew::runtime {

using geometry::surface_tolerance;  // the depth below which a point inside counts as on it

/// end_inside for every wrapped segment with an end inside its surface; pass_through for every
/// (strand segment, surface it does not wrap, or wraps but did not touch) whose straight parts
/// run deeper than surface_tolerance inside (the deepest part of that segment). Uses ws as
/// last evaluated.
std::vector<SurfaceFinding> check_surfaces(const ir::Model& ir_model, const Model& model,
                                           const Workspace& ws);

}  // namespace sinew::runtime
