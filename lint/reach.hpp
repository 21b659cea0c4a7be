// How far apart two nodes can ever be: each node reached from a grounded node through bones
// (taken as rigid at their rest length) and insertions lies within a known radius of that
// grounded node, so two such nodes are at most |g_a - g_b| + r_a + r_b apart. Nodes that no
// chain of bones ties to the ground are unbounded.
#pragma once
#include <optional>
#include <vector>

#include "lint/context.hpp"

namespace sinew::lint {

class Reach {
 public:
  explicit Reach(const Context& cx);
  /// Upper bound in mm on the distance between the nodes, or nullopt when unbounded.
  std::optional<double> max_distance(ir::NodeId a, ir::NodeId b) const;
  /// Upper bound in mm on the length of the element's path (nullopt if unbounded).
  std::optional<double> max_length(const ir::Element& e) const;

 private:
  const ir::Model& m_;
  std::vector<int32_t> source_;  ///< the grounded node each node is tied to, -1 = none
  std::vector<double> radius_;   ///< mm
};

/// True for laws whose tension depends on the element's fixed rest length.
bool uses_rest_length(ir::LawKind k);

}  // namespace sinew::lint
