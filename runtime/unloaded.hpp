// Nodes that carry no force at equilibrium (docs/physics.md, "Unloaded nodes"): every element
// that reaches them (directly or through an insertion on their bone) is slack or at zero
// tension, and no load, pressed contact or loaded anchored surface acts on them. Their position
// is undetermined (any nearby position is an equilibrium too) while every tension is exact, so
// newton holds them where they are in its mechanism check and reports them, instead of a
// mechanism. Internal to runtime/.
#pragma once
#include <cstdint>
#include <vector>

#include "runtime/packed.hpp"
#include "runtime/state.hpp"

namespace sinew::runtime {

/// Per primary node, the elements whose path touches it (through any node it carries) and the
/// surfaces anchored to it. Built once (allocates).
struct Incidence {
  std::vector<uint32_t> element_begin;  ///< n + 1 offsets into `elements`
  std::vector<int32_t> elements;
  std::vector<uint32_t> surface_begin;  ///< n + 1 offsets into `surfaces`
  std::vector<int32_t> surfaces;
  std::vector<uint8_t> loaded;  ///< n: 1 when an external load acts on it or a node it carries
};

Incidence node_incidence(const Model& model);

/// Sets inc.loaded again from model's loads (after they changed; no allocation).
void mark_loaded(const Model& model, Incidence& inc);

/// Sets out[i] = 1 for every primary node with coordinates that carries no force at ws:
/// every element at it carries |T| <= `zero_tension` (N: slack, or unstressed at its rest
/// length), and no load, no contact pressed beyond it, no anchored surface with a reaction above
/// it. Returns how many. `out` must have model.nodes() entries (no allocation).
int find_unloaded(const Model& model, const Incidence& inc, const Workspace& ws,
                  double zero_tension, std::vector<uint8_t>& out);

}  // namespace sinew::runtime
