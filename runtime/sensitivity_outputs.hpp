// What sensitivities differentiate (sensitivity.hpp): the outputs read from an evaluated
// state, in the order the rows list them, and the inputs every case has as parameters.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ir/model.hpp"
#include "runtime/packed.hpp"
#include "runtime/solve.hpp"
#include "runtime/state.hpp"

namespace sinew::runtime {

struct Output {
  enum class Kind : uint8_t { tension, position, reaction };
  Kind kind = Kind::tension;
  size_t index = 0;  ///< element or node
  int axis = 0;      ///< position / reaction: 0, 1, 2 = x, y, z
  std::string name;  ///< "tension:AC", "position:H.x", "reaction:G.y"
  std::string unit;  ///< "N" or "mm"
};

/// Every element's tension, every node's position and every reaction `result` reports.
std::vector<Output> sensitivity_outputs(const ir::Model& ir_model, const CaseResult& result);

/// The outputs' values at the evaluated state `ws` of `model` (as collect_result reports them).
void output_values(const ir::Model& ir_model, const Model& model, const Workspace& ws,
                   const std::vector<Output>& outputs, Eigen::VectorXd& y);

}  // namespace sinew::runtime
