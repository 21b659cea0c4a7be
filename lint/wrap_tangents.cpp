#include "lint/wrap_tangents.hpp"

#include "geometry/tangents.hpp"
#include "lint/vec3.hpp"

namespace sinew::lint {

std::optional<WrapTangents> wrap_tangents(const ir::Model& m, const ir::Surface& s, int side,
                                          const ir::Vec3& a, const ir::Vec3& b) {
  using namespace vec;
  Vec3 c = s.anchor_a ? m.node(*s.anchor_a).position : s.center;
  std::optional<geometry::TangentPoints> t;
  if (s.kind == ir::SurfaceKind::sphere) {
    t = geometry::sphere_tangents(a, b, c, s.radius, side);
  } else {
    Vec3 axis_dir = s.axis;
    if (s.anchor_a && s.anchor_b) axis_dir = sub(m.node(*s.anchor_b).position, c);
    auto axis = unit(axis_dir);
    if (!axis) return std::nullopt;
    t = geometry::cylinder_tangents(a, b, c, *axis, s.radius, side);
  }
  if (!t) return std::nullopt;
  return WrapTangents{t->at_a, t->at_b};
}

}  // namespace sinew::lint
