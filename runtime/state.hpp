// The mutable state of a solve and the evaluation both solvers share: positions from the
// generalized coordinates, element lengths and tensions, node forces, contacts, energy.
// A Workspace is sized once by init_workspace(); evaluating never allocates.
#pragma once
#include <Eigen/Core>
#include <span>
#include <vector>

#include "runtime/packed.hpp"
#include "runtime/wrap.hpp"

namespace sinew::runtime {

struct Workspace {
  Eigen::VectorXd q;               ///< dof: coordinates along each node's basis, mm
  Eigen::Matrix3Xd x;              ///< 3 x n: node positions, mm
  Eigen::Matrix3Xd force;          ///< 3 x n: net force on each node (elements, loads, contact), N
  Eigen::Matrix3Xd primary_force;  ///< 3 x n: forces gathered on primary nodes, N
  Eigen::VectorXd gen_force;       ///< dof: generalized force J^T force = -dE/dq, N
  std::vector<double> length;      ///< m: path length, mm
  std::vector<double> tension;     ///< m: N
  std::vector<double> tangent;     ///< m: dT/dl, N/mm
  std::vector<SegmentGeometry> seg;   ///< per path index: the segment starting there
  std::vector<SegmentGeometry> wrap;  ///< per packed wrap: its surface's piece of the segment
  std::vector<SegmentGeometry> wrap_scratch;  ///< per packed wrap: energy_at's pieces
  Eigen::Matrix3Xd surface_force;  ///< 3 x s: force each surface applies to strands and nodes, N
  std::vector<Eigen::Vector3d> contact_normal;  ///< per contact: outward unit normal
  std::vector<double> contact_force;            ///< per contact: normal force, N (>= 0)
  std::vector<uint8_t> contact_active;          ///< per contact: 1 while pressed on
  /// Empty (the solvers): a contact is active while its node is on the surface and pushed
  /// into it. Else per contact: 1 held active, 0 held released, whatever the gap and the push
  /// (sensitivities differentiate at a fixed active set, sensitivity.hpp).
  std::vector<uint8_t> contact_hold;
  /// Empty: an active contact's normal force cancels the push. Else (with contact_hold) per
  /// contact: the normal force of an active contact, N, a free unknown of the sensitivities.
  std::vector<double> contact_given;
  double energy = 0;                            ///< N mm
  Eigen::VectorXd q_trial;                      ///< dof: line search / relax scratch
  Eigen::Matrix3Xd x_trial;                     ///< 3 x n scratch
};

void init_workspace(const Model& model, Workspace& ws);

/// Exchanges the evaluated state of a and b (coordinates, positions, forces, tensions,
/// geometry, contacts, energy) without allocating.
void swap_states(Workspace& a, Workspace& b);

/// x = positions for coordinates q.
void compute_positions(const Model& model, const Eigen::VectorXd& q, Eigen::Matrix3Xd& x);

/// Segment starting at path index `p` for positions x (wrapped when it has wraps). `pieces`
/// (indexed like model.wraps, or empty: pieces on the stack, dropped) receives each of its
/// wraps' own piece.
SegmentGeometry segment_geometry(const Model& model, const Eigen::Matrix3Xd& x, size_t p,
                                 std::span<SegmentGeometry> pieces = {});

/// Evaluates everything at ws.q (positions, tensions, forces, contacts, generalized force,
/// energy unless `with_energy` is false). Contacts on a surface that the node presses become
/// active and cancel the push.
void evaluate(const Model& model, Workspace& ws, bool with_energy = true);

/// How many ends of wrapped segments lie inside their wrap's surface at positions x (by more
/// than 1e-6 mm + 1e-6 r): such a segment is solved straight (S7010), its wrap ignored.
int wrap_ends_inside(const Model& model, const Eigen::Matrix3Xd& x);

/// The end of a wrapped segment nearest to (or deepest inside) its surface: wrap index, node,
/// and its height above the surface (mm; negative inside). wrap -1 when no end is within
/// `margin` mm of its surface.
struct WrapEnd {
  int32_t wrap = -1, node = -1;
  double height = 0;
};
WrapEnd lowest_wrap_end(const Model& model, const Eigen::Matrix3Xd& x, double margin);

/// The forces (node, surface, contact, generalized) of the tensions in ws.tension at the
/// geometry of the last evaluate(), which is kept: newton's tension correction below the
/// positions' resolution (docs/physics.md, "The rounding floor").
void forces_from_tensions(const Model& model, Workspace& ws);

/// Total potential energy (N mm) at coordinates q, using ws.x_trial as scratch.
double energy_at(const Model& model, const Eigen::VectorXd& q, Workspace& ws);

/// x = positions for q, then every contact node inside its surface moved back onto it. With
/// `hold` (per contact, e.g. the active set before a Newton step), those contacts' nodes are
/// also moved back onto the surface from outside: a step along the tangent plane of a curved
/// surface leaves it by a second-order gap, which must not release the contact.
void project_contacts(const Model& model, Eigen::VectorXd& q, Eigen::Matrix3Xd& x,
                      const std::vector<uint8_t>* hold = nullptr);

/// The first path index p whose straight segment has zero length while its element pulls with
/// |T| > min_tension (N), or -1. Such a pull has no direction: evaluate() applies no force for
/// it, so a "balanced" state with one is not an equilibrium.
int32_t collapsed_segment(const Model& model, const Workspace& ws, double min_tension);

/// Curvature of contact c's surface at its node (1/mm): the projector onto the directions in
/// which the surface curves away (sphere: its tangent plane; cylinder: the cross-section's
/// tangent) over the node's distance from the centre / axis.
Eigen::Matrix3d contact_curvature(const Model& model, const Workspace& ws, size_t c);

/// Signed clearance (mm) of contact c's node from its surface at positions ws.x, less the
/// node's radius: negative inside.
double contact_gap(const Model& model, const Workspace& ws, size_t c);

struct Residual {
  double value = 0;   ///< N: largest generalized force norm of any node
  int32_t node = -1;  ///< the node where it is
};
/// Largest residual of ws.gen_force over the primary nodes that have coordinates.
Residual max_residual(const Model& model, const Workspace& ws);

}  // namespace sinew::runtime
