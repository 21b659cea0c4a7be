// The wrap geometry the solvers use is geometry/wrap.hpp, shared with lint (so the mechanism
// check sees the same tangent points as the solve); these names keep the runtime's spelling.
#pragma once
#include "geometry/wrap.hpp"

namespace sinew::runtime {

using geometry::cylinder_length_hessian;
using geometry::cylinder_segment;
using geometry::Obstacle;
using geometry::obstacle_segment;
using geometry::SegmentGeometry;
using geometry::sphere_length_hessian;
using geometry::sphere_segment;
using geometry::straight_segment;
using geometry::wrap_sequence;

}  // namespace sinew::runtime
