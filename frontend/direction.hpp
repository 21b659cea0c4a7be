// PRIVATE to frontend/: the unit vector of a direction as written (an axis, a plane normal).
#pragma once
#include <algorithm>
#include <cmath>
#include <optional>

#include "ir/model.hpp"

namespace sinew::frontend {

/// `v` scaled to length 1, or nullopt when it is zero or not finite. The components are first
/// divided by the largest magnitude, so that squaring cannot overflow (1e200) or underflow
/// (1e-300) to a wrong length: any finite non-zero direction has a unit vector.
inline std::optional<ir::Vec3> unit_direction(const ir::Vec3& v) {
  const double big = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
  if (!(big > 0) || !std::isfinite(big)) return std::nullopt;
  const ir::Vec3 s{v[0] / big, v[1] / big, v[2] / big};
  const double n = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);  // in [1, sqrt(3)]
  return ir::Vec3{s[0] / n, s[1] / n, s[2] / n};
}

}  // namespace sinew::frontend
