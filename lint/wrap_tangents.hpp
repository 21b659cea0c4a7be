// Where a wrapped segment leaves its end nodes at the start positions, for the mechanism
// check: the tangent points of the path over a sphere or of the helix over a cylinder on the
// wrap's side, from the geometry the solvers use (geometry/, shared with runtime/).
#pragma once
#include <optional>

#include "ir/model.hpp"

namespace sinew::lint {

struct WrapTangents {
  ir::Vec3 at_a{}, at_b{};  ///< mm, where the path meets the surface after a / before b
};

/// The wrap of segment a -> b over `s` (side as in ir::Wrap), or nothing when the path is
/// straight there (the line misses the surface on that side, or an end is inside it).
std::optional<WrapTangents> wrap_tangents(const ir::Model& m, const ir::Surface& s, int side,
                                          const ir::Vec3& a, const ir::Vec3& b);

}  // namespace sinew::lint
