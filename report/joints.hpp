// Joint angles for the results: the flexion at every node where exactly two bones meet end to
// end, now and at the start (the model as written), so a posture solve (mode i) reports how
// far each joint turned. Pure functions of the IR and a solved case. Units: degrees.
#pragma once
#include <vector>

#include "ir/model.hpp"
#include "runtime/solve.hpp"

namespace sinew::cli {

struct JointAngle {
  ir::NodeId node;                 ///< where the two bones meet
  ir::ElementId proximal, distal;  ///< the bones, in element order
  double angle_deg = 0;            ///< flexion now: 0 when the bones are in line
  double start_deg = 0;            ///< flexion at the start positions
};

/// Nodes shared by the end points of exactly two bones (a bone's inner via points do not
/// count; a node with three or more bones is not a joint of a chain and is left out).
std::vector<JointAngle> joint_angles(const ir::Model& model, const runtime::CaseResult& c);

}  // namespace sinew::cli
