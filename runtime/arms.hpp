// Moment arms and joint torques at a solved posture (docs/physics.md, "Moment arms").
// A joint is a node where exactly two bones end (the first in element order is proximal);
// turning it turns its distal side rigidly about an axis through the joint node. A strand's
// moment arm about that axis is r = -dL/dtheta (mm), computed exactly from the wrapped path:
// the sum, over the straight parts of its path, of the unit direction dotted with the
// difference of the rigid-rotation velocities omega x (p - c) of the part's two ends (tangent
// points ride on their surface). Units: mm, N, N mm, rad. Eigen stays in the .cpp.
#pragma once
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ir/model.hpp"
#include "runtime/solve.hpp"

namespace sinew::runtime {

struct JointAxis {
  std::string name;  ///< "flexion", "abduction" or "rotation"
  ir::Vec3 axis{};   ///< unit
};

/// A joint and which parts of the model turn with it.
struct Joint {
  ir::NodeId node;                  ///< the centre of rotation c
  ir::ElementId proximal, distal;   ///< the two bones that end there
  bool hinge = false;               ///< the node is a hinge: one axis
  std::vector<JointAxis> axes;      ///< flexion first; ball joints add abduction and rotation
  std::vector<bool> node_moves;     ///< per IR node: on the distal side (turns with the joint)
  std::vector<bool> surface_moves;  ///< per IR surface: anchored to a node on the distal side
};

/// One strand's moment arm about one axis of one joint.
struct MomentArm {
  ir::ElementId element;
  size_t joint = 0;       ///< index into JointMechanics::joints
  size_t axis = 0;        ///< index into that joint's axes
  double moment_arm = 0;  ///< mm, -dL/dtheta: > 0 when the strand's tension turns the joint
                          ///< the positive way about the axis (flexion for the flexion axis)
};

/// The moment of the strands that cross a joint about one of its axes, and the check.
struct JointTorque {
  size_t joint = 0, axis = 0;
  double torque = 0;  ///< N mm, sum of T r over the strands crossing the joint
  /// N mm, the moment about the same axis of everything else acting on the distal side:
  /// point loads, support reactions and contact forces at its nodes, bones crossing the joint.
  double other = 0;
};

struct JointMechanics {
  std::vector<Joint> joints;
  std::vector<MomentArm> moment_arms;  ///< strands (not bones) that cross each joint
  std::vector<JointTorque> torques;    ///< one per joint and axis
};

/// The joints of `model` at node positions `x` (mm, one per IR node), their axes and sides.
std::vector<Joint> find_joints(const ir::Model& model, std::span<const ir::Vec3> x);

/// The wrapped path length (mm) of element `e` at positions `x` (anchored surfaces follow
/// their nodes, fixed ones stay), as the runtime computes it.
double path_length(const ir::Model& model, std::span<const ir::Vec3> x, ir::ElementId e);

/// dL/dtheta (mm/rad) of element `e` when the nodes and surfaces flagged in `joint` turn about
/// the unit `axis` through the joint node, exact (no finite differences).
double length_rate(const ir::Model& model, std::span<const ir::Vec3> x, ir::ElementId e,
                   const Joint& joint, const ir::Vec3& axis);

/// True when element `e` has path nodes or wrapped surfaces on both sides of `joint`.
bool crosses(const ir::Model& model, std::span<const ir::Vec3> x, ir::ElementId e,
             const Joint& joint);

/// Moment arms, torques and the torque check of solved case `c` (of case `which`, for its
/// point loads). Empty when the case did not converge.
JointMechanics joint_mechanics(const ir::Model& model, const CaseResult& c,
                               std::optional<ir::CaseId> which);

}  // namespace sinew::runtime
