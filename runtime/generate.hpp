// Generated networks of a given size for tests and benchmarks (newton vs relax timing).
// All are tension-only strands (EA in N) with grounded supports and downward point loads
// (N, along -z), so each has one stable equilibrium; positions in mm.
#pragma once
#include <cstddef>

#include "ir/model.hpp"

namespace sinew::runtime::generate {

struct Options {
  double ea = 785;        ///< N: axial stiffness of every strand (1 GPa, r = 0.5 mm)
  double spacing = 10;    ///< mm between neighbouring nodes
  double load = 1;        ///< N downward at every loaded node
  double prestretch = 0;  ///< strain of the start geometry over the rest lengths (>= 0)
};

/// A cable of `nodes` nodes (>= 3) along x, both ends grounded, every inner node loaded.
ir::Model chain(size_t nodes, const Options& options = {});

/// A square net of nx x ny nodes (>= 3 each): the border grounded, the inside loaded.
ir::Model mesh(size_t nx, size_t ny, const Options& options = {});

/// A binary tree of `depth` levels (>= 2): the root grounded at the top, 2^(depth-1) leaves
/// at the bottom, each pulled away from its parent along their strand.
ir::Model tree(size_t depth, const Options& options = {});

}  // namespace sinew::runtime::generate
