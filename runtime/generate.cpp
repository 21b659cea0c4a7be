#include "runtime/generate.hpp"

#include <cmath>
#include <string>

namespace sinew::runtime::generate {
namespace {

ir::NodeId add_node(ir::Model& m, std::string name, ir::Vec3 at, bool grounded) {
  ir::Node n;
  n.name = std::move(name);
  n.position = at;
  n.kind = grounded ? ir::NodeKind::grounded : ir::NodeKind::free;
  m.nodes.push_back(std::move(n));
  return ir::NodeId(static_cast<int32_t>(m.nodes.size() - 1));
}

void add_strand(ir::Model& m, ir::NodeId a, ir::NodeId b, const Options& o) {
  ir::Element e;
  e.name = "S" + std::to_string(m.elements.size());
  e.kind = ir::ElementKind::tendon;
  e.path = {a, b};
  const auto& pa = m.node(a).position;
  const auto& pb = m.node(b).position;
  const double l = std::hypot(pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]);
  e.rest_length = l / (1 + o.prestretch);
  e.law.kind = ir::LawKind::tension_linear;
  e.law.ea = o.ea;
  e.radius = 0.5;
  e.modulus = o.ea / (3.141592653589793 * 0.25);
  m.elements.push_back(std::move(e));
}

/// The default case: a downward load on each listed node.
void load_nodes(ir::Model& m, const std::vector<ir::NodeId>& nodes, const Options& o) {
  ir::LoadCase c;
  c.name = "load";
  for (ir::NodeId n : nodes) c.loads.push_back({n, {0, 0, -o.load}});
  m.cases.push_back(std::move(c));
}

}  // namespace

ir::Model chain(size_t nodes, const Options& o) {
  ir::Model m;
  std::vector<ir::NodeId> loaded;
  for (size_t i = 0; i < nodes; ++i) {
    const bool end = i == 0 || i + 1 == nodes;
    const ir::NodeId id =
        add_node(m, "C" + std::to_string(i), {static_cast<double>(i) * o.spacing, 0, 0}, end);
    if (!end) loaded.push_back(id);
    if (i > 0) add_strand(m, ir::NodeId(id.value - 1), id, o);
  }
  load_nodes(m, loaded, o);
  return m;
}

ir::Model mesh(size_t nx, size_t ny, const Options& o) {
  ir::Model m;
  std::vector<ir::NodeId> loaded;
  const auto at = [&](size_t i, size_t j) { return ir::NodeId(static_cast<int32_t>(j * nx + i)); };
  for (size_t j = 0; j < ny; ++j)
    for (size_t i = 0; i < nx; ++i) {
      const bool border = i == 0 || j == 0 || i + 1 == nx || j + 1 == ny;
      const ir::NodeId id = add_node(
          m, "M" + std::to_string(i) + "_" + std::to_string(j),
          {static_cast<double>(i) * o.spacing, static_cast<double>(j) * o.spacing, 0}, border);
      if (!border) loaded.push_back(id);
    }
  for (size_t j = 0; j < ny; ++j)
    for (size_t i = 0; i < nx; ++i) {
      const bool border_row = j == 0 || j + 1 == ny, border_col = i == 0 || i + 1 == nx;
      if (i + 1 < nx && !border_row) add_strand(m, at(i, j), at(i + 1, j), o);
      if (j + 1 < ny && !border_col) add_strand(m, at(i, j), at(i, j + 1), o);
    }
  load_nodes(m, loaded, o);
  return m;
}

ir::Model tree(size_t depth, const Options& o) {
  ir::Model m;
  // Level d (0 = the grounded root at the top) has 2^d nodes at height -d * spacing, spread
  // over the leaves' width; each leaf is pulled away from its parent, so every strand is taut.
  const size_t leaves = size_t{1} << (depth - 1);
  std::vector<ir::NodeId> previous;
  for (size_t d = 0; d < depth; ++d) {
    const size_t count = size_t{1} << d;
    std::vector<ir::NodeId> level;
    for (size_t k = 0; k < count; ++k) {
      const double x =
          (static_cast<double>(k) + 0.5) * static_cast<double>(leaves / count) * o.spacing;
      level.push_back(add_node(m, "T" + std::to_string(d) + "_" + std::to_string(k),
                               {x, 0, -static_cast<double>(d) * o.spacing}, d == 0));
      if (!previous.empty()) add_strand(m, previous[k / 2], level.back(), o);
    }
    previous = std::move(level);
  }
  ir::LoadCase c;
  c.name = "load";
  for (ir::NodeId leaf : previous) {
    const ir::Element& strand = m.elements[static_cast<size_t>(leaf.value - 1)];
    const auto& from = m.node(strand.path.front()).position;
    const auto& to = m.node(leaf).position;
    const double dx = to[0] - from[0], dz = to[2] - from[2], n = std::hypot(dx, dz);
    c.loads.push_back({leaf, {o.load * dx / n, 0, o.load * dz / n}});
  }
  m.cases.push_back(std::move(c));
  return m;
}

}  // namespace sinew::runtime::generate
