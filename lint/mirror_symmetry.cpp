// W1013: a mirrored pair that is no longer symmetric: the image of a node is not the
// reflection of the original across the mirror plane (tolerance 1e-6 mm relative to the
// model's size), or paired elements differ in kind, rest length, modulus, radius or law.
// Usually one side was edited after mirroring.
#include <fmt/format.h>

#include <cmath>
#include <map>

#include "lint/rules.hpp"

namespace sinew::lint {
namespace {

double dot(const ir::Vec3& a, const ir::Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

ir::Vec3 reflect(const ir::Vec3& x, const ir::Vec3& point, const ir::Vec3& unit_normal) {
  double d = dot({x[0] - point[0], x[1] - point[1], x[2] - point[2]}, unit_normal);
  return {x[0] - 2 * d * unit_normal[0], x[1] - 2 * d * unit_normal[1],
          x[2] - 2 * d * unit_normal[2]};
}

bool close(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)) + 1e-12;
}

// The first property in which two paired elements differ, or empty.
std::string element_difference(const ir::Element& a, const ir::Element& b) {
  if (a.kind != b.kind) return "kind";
  if (!close(a.rest_length, b.rest_length))
    return fmt::format("rest length ({:g} mm vs {:g} mm)", a.rest_length, b.rest_length);
  if (!close(a.modulus, b.modulus))
    return fmt::format("modulus ({:g} vs {:g} N/mm^2)", a.modulus, b.modulus);
  if (!close(a.radius, b.radius))
    return fmt::format("radius ({:g} mm vs {:g} mm)", a.radius, b.radius);
  if (a.law.kind != b.law.kind) return "law";
  if (!close(a.law.ea, b.law.ea)) return fmt::format("EA ({:g} N vs {:g} N)", a.law.ea, b.law.ea);
  if (a.path.size() != b.path.size()) return "number of path nodes";
  return {};
}

double model_scale(const ir::Model& m) {
  double s = 1;
  for (const auto& n : m.nodes)
    for (double c : n.position) s = std::max(s, std::abs(c));
  return s;
}

}  // namespace

void check_mirror_symmetry(Context& cx) {
  const ir::Model& m = cx.model();
  double tol = 1e-6 * model_scale(m);
  for (const auto& mirror : m.mirrors) {
    double len = std::sqrt(dot(mirror.plane_normal, mirror.plane_normal));
    if (len <= 0) continue;
    ir::Vec3 nrm{mirror.plane_normal[0] / len, mirror.plane_normal[1] / len,
                 mirror.plane_normal[2] / len};
    for (const auto& [a, b] : mirror.nodes) {
      if (a.index() >= m.nodes.size() || b.index() >= m.nodes.size()) continue;
      const ir::Node& na = m.node(a);
      const ir::Node& nb = m.node(b);
      ir::Vec3 want = reflect(na.position, mirror.plane_point, nrm);
      double off = distance(want, nb.position);
      std::string why;
      if (na.kind != nb.kind)
        why =
            fmt::format("kinds differ ({} vs {})", ir::to_string(na.kind), ir::to_string(nb.kind));
      else if (off > tol)
        why = fmt::format("it is {:.4g} mm from the reflection of {}", off,
                          quoted(na.name, a.index()));
      else if (!close(na.radius, nb.radius))
        why = fmt::format("radii differ ({:g} mm vs {:g} mm)", na.radius, nb.radius);
      if (why.empty()) continue;
      cx.report(
          {.code = support::Code::lint_asymmetric_mirror,
           .where = nb.prov,
           .message = fmt::format("node {} is not the mirror image of {}: {}",
                                  quoted(nb.name, b.index()), quoted(na.name, a.index()), why),
           .label = "mirrored node",
           .related = {{na.prov, "original"}, {mirror.prov, "mirror `" + mirror.name + "`"}},
           .notes = {fmt::format("expected at ({:.4g}, {:.4g}, {:.4g}) mm", want[0], want[1],
                                 want[2])},
           .help = "edit both sides alike, or mirror after the edit"});
    }
    for (const auto& [a, b] : mirror.elements) {
      if (a.index() >= m.elements.size() || b.index() >= m.elements.size()) continue;
      const ir::Element& ea = m.element(a);
      const ir::Element& eb = m.element(b);
      std::string why = element_difference(ea, eb);
      if (why.empty()) continue;
      cx.report(
          {.code = support::Code::lint_asymmetric_mirror,
           .where = eb.prov,
           .message = fmt::format("element {} is not the mirror image of {}: its {} differs",
                                  quoted(eb.name, b.index()), quoted(ea.name, a.index()), why),
           .label = "mirrored element",
           .related = {{ea.prov, "original"}, {mirror.prov, "mirror `" + mirror.name + "`"}},
           .help = "edit both sides alike, or mirror after the edit"});
    }
  }
}

}  // namespace sinew::lint
