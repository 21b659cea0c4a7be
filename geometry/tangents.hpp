// The wrap geometry of geometry/wrap.hpp for code without Eigen (lint/): where a segment
// a -> b meets a sphere or an infinite cylinder, on plain 3-arrays. Lengths mm.
#pragma once
#include <array>
#include <optional>

namespace sinew::geometry {

using Point = std::array<double, 3>;

struct TangentPoints {
  Point at_a{}, at_b{};  ///< mm, where the path meets the surface after a / before b
};

/// sphere_segment's tangent points (centre c, radius r, side as there), or nothing when the
/// path is straight (the line misses the sphere on that side, or an end is inside it).
std::optional<TangentPoints> sphere_tangents(const Point& a, const Point& b, const Point& c,
                                             double r, int side);

/// cylinder_segment's tangent points (through c along unit `axis`, radius r, side as there).
std::optional<TangentPoints> cylinder_tangents(const Point& a, const Point& b, const Point& c,
                                               const Point& axis, double r, int side);

}  // namespace sinew::geometry
