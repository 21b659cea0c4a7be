// Connected parts of the network: nodes joined by an element's path, an insertion joined to
// its bone's end nodes, an anchored surface joined to its anchors.
#pragma once
#include <vector>

#include "ir/model.hpp"

namespace sinew::lint {

struct Parts {
  std::vector<int32_t> part_of;  ///< node index -> part id (dense, 0..count-1)
  int32_t count = 0;
};

Parts connected_parts(const ir::Model& m);

}  // namespace sinew::lint
