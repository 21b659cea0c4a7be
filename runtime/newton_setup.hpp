// newton's set-up that depends on a lowered case's shape alone (internal to runtime/): the
// Hessian's sparse pattern (upper triangle, permuted), its fill-reducing ordering, the
// symbolic factorisation and the scatter slots of every element's node blocks. It reads
// nothing but the Shape below, so every case of the same shape, whatever its numbers, gets
// the same set-up, and a NewtonSolver built on a kept one computes exactly (bit for bit) what
// one building its own does. The numbers a solve starts from (start positions, loads, bases,
// the rounding floor, scales) are the solver's, read at its construction (and refresh()).
#pragma once
#include <Eigen/SparseCore>
#include <cstdint>
#include <memory>
#include <vector>

#include "runtime/factor.hpp"
#include "runtime/packed.hpp"
#include "runtime/solve.hpp"

namespace sinew::runtime {

/// Everything newton's set-up reads from a Model: the coordinates of each primary node, each
/// node's weighted sources (an insertion's bone ends; a zero weight counts as no source, as
/// it adds no entry), every element's path and every contact's node; and the factorisation
/// asked for. Two models with equal shapes have the same set-up.
struct Shape {
  int32_t dof = 0;
  Factorization mode = Factorization::automatic;
  std::vector<int32_t> dof_offset;  ///< n
  std::vector<uint8_t> dof_count;   ///< n
  std::vector<int32_t> sources;     ///< 2 n: source[i][k], or -1 where weight[i][k] == 0
  std::vector<uint32_t> path_begin;
  std::vector<int32_t> path_nodes;
  std::vector<int32_t> contact_nodes;
  size_t hash = 0;  ///< of all the above: a quick inequality test, never the equality one

  bool operator==(const Shape&) const = default;
};

Shape shape_of(const Model& model, Factorization mode);

/// Immutable once built: shared by any number of solvers on any threads. A solver copies the
/// pattern (its values are the solver's) and the analysed factor (numeric state too).
struct NewtonSetup {
  Shape shape;
  std::vector<int> perm;                ///< dof -> row in `hessian` (fill-reducing ordering)
  Eigen::SparseMatrix<double> hessian;  ///< dof x dof, upper, permuted, compressed; values 0
  std::vector<int32_t> diag;            ///< per row: index of the diagonal in hessian's values
  /// Scatter slots: for element e and path positions (a, b), pair_slot[pair_base[e] + a *
  /// count + b] is where that node block's entries start in `slots`, in the order of
  /// newton.cpp's for_each_generalized; each is an index into the Hessian's values, or -1
  /// (lower triangle).
  std::vector<uint32_t> pair_base, pair_slot;
  std::vector<int32_t> slots;
  SparseFactor factor;  ///< ordered and analysed, never factorised
};

/// Builds the set-up of `model`'s shape (allocates: the pattern, the ordering, the analysis).
std::shared_ptr<const NewtonSetup> build_setup(const Model& model, Factorization mode);

}  // namespace sinew::runtime
