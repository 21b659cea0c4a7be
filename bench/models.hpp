// Models for the benchmarks: generated networks (runtime::generate) by family and size, the
// example models compiled from examples/**.sinew, and the text of large generated sources for
// the compile-throughput benchmarks. Units: mm, N.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "ir/model.hpp"

namespace sinew::bench {

enum class Family { chain, mesh, tree };
std::string_view to_string(Family f);

/// A generated network of `family` with about `nodes` nodes (meshes are square, trees have
/// 2^depth - 1 nodes), prestretched 1% so that every strand starts taut.
ir::Model generated(Family family, size_t nodes);

struct Example {
  std::string name;  ///< path relative to examples/, e.g. "legacy/finger.sinew"
  ir::Model model;
};
/// Every examples/**.sinew that compiles without error (sorted by path).
std::vector<Example> compiled_examples();

/// A legacy netlist (JOINT/TENDON lines only) of about `bytes` bytes: a square net of
/// joints, each tied to its right and upper neighbours. Sets `statements` to its line count.
std::string legacy_netlist(size_t bytes, size_t& statements);

/// A full-language model that generates `elements` tendons (and elements + 1 joints) with
/// two `for` loops over a chain.
std::string loop_model(size_t elements);

}  // namespace sinew::bench
