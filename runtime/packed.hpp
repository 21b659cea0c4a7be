// The packed solver model: ir::Model lowered for one load case into flat arrays (struct of
// arrays, MuJoCo-style), with node kinds turned into generalized coordinates.
//
// Every node's position is affine in the generalized coordinates q (mm):
//   x_i = sum_k weight[i][k] * (start[s_k] + basis[s_k] * q[dof_offset[s_k] ..])
// with s_k = source[i][k] a "primary" node (free, hinge, slider, grounded). A primary node is
// its own single source (weight 1, 0); an insertion node has its bone's end nodes as sources
// with weights (1 - t, t), so its load passes to them in that ratio through J^T.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "ir/model.hpp"
#include "runtime/laws.hpp"

namespace sinew::runtime {

struct PackedSurface {
  ir::SurfaceKind kind = ir::SurfaceKind::sphere;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< mm (fixed surfaces)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< cylinder axis, unit
  double radius = 0;                                 ///< mm
  int32_t anchor_a = -1, anchor_b = -1;              ///< node indices, -1 = none
};

struct PackedWrap {
  int32_t element = 0, segment = 0, surface = 0;
  int8_t side = 0;  ///< 0 shortest; cylinder: +1 / -1 sense about its axis; sphere: -1 long way
};

struct Contact {
  int32_t node = 0, surface = 0;
};

struct Model {
  // ---- nodes: n = node count --------------------------------------------------------------
  Eigen::Matrix3Xd start;                      ///< 3 x n, start positions, mm
  std::vector<int32_t> dof_offset;             ///< n: first coordinate of a primary node, -1 none
  std::vector<uint8_t> dof_count;              ///< n: 0..3 (0 for insertions and held nodes)
  std::vector<Eigen::Matrix3d> basis;          ///< n: orthonormal allowed directions (columns)
  std::vector<std::array<int32_t, 2>> source;  ///< n: primary nodes that carry this node
  std::vector<std::array<double, 2>> weight;   ///< n: their weights (sum 1)
  std::vector<uint8_t> is_primary;             ///< n: 1 unless an insertion
  std::vector<double> node_radius;             ///< n: mm (contact clearance)
  Eigen::Matrix3Xd load;                       ///< 3 x n, external point loads, N
  // ---- elements: m = element count --------------------------------------------------------
  std::vector<uint32_t> path_begin;  ///< m + 1 offsets into path_nodes
  std::vector<int32_t> path_nodes;   ///< node indices of every element's path, concatenated
  std::vector<int32_t> seg_wrap;     ///< per path index p (segment p -> p + 1): first wrap, -1
  std::vector<uint32_t> seg_wraps;   ///< per path index p: how many wraps (consecutive, in order)
  std::vector<PackedLaw> laws;       ///< m, with the case's settings applied
  std::vector<double> nominal_ea;    ///< m: EA (N) used by relax's node stiffness
  std::vector<uint8_t> compresses;   ///< m: 1 for laws that carry compression
  std::vector<std::array<double, 2>> table_points;  ///< (strain, tension N) of table laws
  // ---- surfaces, wraps, contacts ----------------------------------------------------------
  std::vector<PackedSurface> surfaces;
  std::vector<PackedWrap> wraps;
  std::vector<Contact> contacts;
  int32_t dof = 0;  ///< number of generalized coordinates

  size_t nodes() const { return static_cast<size_t>(start.cols()); }
  size_t elements() const { return laws.size(); }
};

/// Lowers `model` for case `which` (nullopt: as written, posture mode).
/// Precondition: ir::verify passed (ids in range, paths of >= 2 nodes, positive lengths).
Model lower(const ir::Model& model, std::optional<ir::CaseId> which);

}  // namespace sinew::runtime
