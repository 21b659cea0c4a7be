// Kinematic posture sweeps (docs/physics.md, "Excursions"): turn one joint's distal side
// rigidly about its flexion axis to each angle and tabulate every strand that crosses it —
// its wrapped path length, excursion and moment arm there. The network is not re-solved:
// every node stays fixed in its bone's frame, as for the moment arms. Units: mm, rad.
#pragma once
#include <optional>
#include <span>
#include <vector>

#include "ir/model.hpp"
#include "runtime/arms.hpp"

namespace sinew::runtime {

struct ExcursionRow {
  double flexion = 0;  ///< rad, the joint's flexion at this posture (0: bones in line)
  ir::ElementId element;
  double length = 0;      ///< mm, wrapped path length
  double excursion = 0;   ///< mm, length minus its length at the sweep's first angle
  double moment_arm = 0;  ///< mm, -dL/dtheta about the flexion axis, exact
  /// N, the strand's tension at this posture's equilibrium (re-solved sweeps only,
  /// runtime/posture_sweep.hpp; a kinematic sweep has none)
  std::optional<double> tension;
  bool slack = false;  ///< re-solved sweeps: the strand is slack there
  /// The strand crosses the joint (every row of a kinematic sweep); a re-solved sweep lists
  /// every strand, and one that does not cross has moment arm 0.
  bool crosses = true;
};

/// The flexion (rad) of `joint` at positions x: the angle between its bones' directions.
double flexion_angle(const ir::Model& model, std::span<const ir::Vec3> x, const Joint& joint);

/// Rows for every angle of `flexions` (rad, absolute) and every strand (not bone) crossing
/// `joint` at positions x, in angle then element order.
std::vector<ExcursionRow> excursion_sweep(const ir::Model& model, std::span<const ir::Vec3> x,
                                          const Joint& joint, std::span<const double> flexions);

}  // namespace sinew::runtime
