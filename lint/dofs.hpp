// The first-order kinematics of a network for the mechanism check: each node's free
// coordinates (columns), and each element's compatibility row, the first-order change of its
// length per unit motion of each column (dl = row . d). Force-source muscles pull whatever
// their length and give no row. Insertions move with their bone's end nodes. A node's contact
// with a surface is a row too: its gap, held along the surface normal.
#pragma once
#include <cstdint>
#include <map>
#include <vector>

#include "lint/context.hpp"
#include "lint/linalg.hpp"

namespace sinew::lint {

inline constexpr size_t kContactRow = SIZE_MAX;  ///< a row that is a node's contact

struct Dofs {
  /// Per node: world directions of its own free coordinates (unit, orthonormal).
  std::vector<std::vector<ir::Vec3>> basis;
  /// Per node: the column of its first free coordinate.
  std::vector<size_t> first_col;
  size_t cols = 0;
  /// Per element with stiffness: its row as column -> coefficient (mm of length per mm).
  std::vector<std::map<size_t, double>> rows;
  std::vector<size_t> row_element;  ///< row -> element index, or kContactRow
  bool planar = false;              ///< every node in one plane: only in-plane motion checked
};

Dofs build_dofs(const Context& cx);

}  // namespace sinew::lint
