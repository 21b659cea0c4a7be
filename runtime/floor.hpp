// The rounding floor of the residual (internal to runtime/; docs/physics.md, "The rounding
// floor"): how large a node's generalized force can be from rounding alone, given the
// tensions, stiffnesses, positions and loads that meet there. A residual within it at every
// node is as balanced as doubles can say; one above it anywhere is a real imbalance.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "runtime/packed.hpp"
#include "runtime/state.hpp"

namespace sinew::runtime {

/// Per node (indexed like Model's nodes; used at primary nodes with coordinates): the
/// rounding of its generalized force. `along` sums tau^2 (B^T u)(B^T u)^T over the element
/// ends that pull it along u (B its basis, tau the rounding of that tension, N); `across`
/// sums the squares of the direction-independent parts (loads, contacts, the rounding of the
/// pull directions), N^2.
struct RoundingFloor {
  std::vector<Eigen::Matrix3d> along;
  std::vector<double> across;
};

/// Sizes `floor` for `model` (allocates; once).
void init_floor(const Model& model, RoundingFloor& floor);

/// Fills `floor` for the state ws (tensions, tangents, geometry of the last evaluate()).
/// Without `with_stiffness`, the rounding of the tensions through their laws (|dT/dl| times
/// the rounding of the length) is left out: what remains is the rounding of the statics alone
/// (sums, pull directions, loads), the floor of a residual computed from given tensions.
void compute_floor(const Model& model, const Workspace& ws, RoundingFloor& floor,
                   bool with_stiffness = true);

/// The least multiple of the rounding floor that any node's residual reaches, over the primary
/// nodes with coordinates (0 when there are none): <= 1 means every residual is within the
/// floor. `node` is where it is largest, `at_node` the floor (N) along that node's residual.
struct FloorCheck {
  double ratio = 0;
  int32_t node = -1;
  double at_node = 0;
};
FloorCheck check_floor(const Model& model, const Workspace& ws, const RoundingFloor& floor);

/// At node i: the norm of its generalized force (N, 0 at a node without coordinates) and
/// the floor along it (N).
struct NodeFloor {
  double residual = 0;
  double at = 0;
};
NodeFloor floor_at(const Model& model, const Workspace& ws, const RoundingFloor& floor, size_t i);

/// mm: the rounding of element e's path length at the positions of ws (each segment's ends
/// and length carry a relative rounding kFloorUlps).
double length_rounding(const Model& model, const Workspace& ws, size_t e);

/// Relative rounding of one double (2^-52) times the safety factor of the sums involved.
inline constexpr double kFloorUlps = 4 * 2.220446049250313e-16;

}  // namespace sinew::runtime
