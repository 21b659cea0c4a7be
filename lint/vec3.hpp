// 3-vector arithmetic on ir::Vec3 for the lint rules (ir/ may not use Eigen). Lengths mm.
#pragma once
#include <cmath>
#include <optional>

#include "ir/model.hpp"

namespace sinew::lint::vec {

using ir::Vec3;

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
/// v / |v|, or nothing for a (near) zero vector.
inline std::optional<Vec3> unit(const Vec3& v) {
  double n = norm(v);
  if (n <= 1e-12) return std::nullopt;
  return scale(v, 1 / n);
}

}  // namespace sinew::lint::vec
