// Re-solved posture sweeps (docs/physics.md, "Posture sweeps"): turn one joint's distal side
// (its held nodes, hinge and slider planes and fixed surfaces) to each flexion angle, solve
// the case again there, warm-started from the previous posture, and tabulate every strand
// (not bone): its tension, wrapped length, excursion and — when it crosses the joint — its
// moment arm at that equilibrium. Point loads keep their direction in space. Units: mm, N, rad.
#pragma once
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "ir/model.hpp"
#include "runtime/arms.hpp"
#include "runtime/excursion.hpp"
#include "runtime/solve.hpp"

namespace sinew::runtime {

/// One posture: the angle asked for, the solve there and, when it converged and held the
/// angle, one row per strand of PostureSweep::strands.
struct Posture {
  double flexion = 0;              ///< rad, asked for (0: bones in line)
  double solved_flexion = 0;       ///< rad, the joint's flexion at the solved positions
  SolveReport report;              ///< the solve at this posture
  bool held = false;               ///< converged, and the solved flexion is the one asked for
  std::vector<ExcursionRow> rows;  ///< with tensions; empty unless `held`
};

struct PostureSweep {
  std::vector<ir::ElementId> strands;  ///< every element but bones, in element order
  std::vector<bool> crosses;           ///< per strand: crosses the joint at the first solve
  std::vector<Posture> postures;       ///< one per angle, in the order asked
};

/// Called after each posture's solve with the model turned there and its whole result (to
/// report what they say; neither is kept, so a long sweep holds only its rows). Returns false
/// to stop the sweep there (that posture is the last one in the sweep).
using PostureVisitor =
    std::function<bool(const ir::Model& pose, const CaseResult& result, const Posture& posture)>;

/// Sweeps `joint` (found at `solved`, the solve of case `which` of `model`) through
/// `flexions` (rad, absolute), re-solving case `which` with `options` at each angle.
/// The excursion of a strand is measured from the first posture that held.
PostureSweep posture_sweep(const ir::Model& model, const CaseResult& solved,
                           std::optional<ir::CaseId> which, const SolverOptions& options,
                           const Joint& joint, std::span<const double> flexions,
                           const PostureVisitor& visit = {});

/// rad: how far a solved flexion may be from the one asked for and still count as held.
inline constexpr double kPostureHeldTolerance = 1e-6;

}  // namespace sinew::runtime
