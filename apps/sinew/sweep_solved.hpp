// `sinew sweep --solve`: the posture sweep that re-solves the case at every angle
// (runtime/posture_sweep.hpp), rendered as table, csv, json or svg.
#pragma once
#include <optional>
#include <span>

#include "apps/sinew/commands.hpp"
#include "engine/session.hpp"
#include "ir/model.hpp"
#include "runtime/arms.hpp"
#include "runtime/solve.hpp"

namespace sinew::cli {

/// Sweeps `joint` of case `which` (solved as `solved`) through `flexions` (rad), solving
/// again at each; reports what each posture's solve says (S7xxx, with the angle as a note)
/// and writes the rows. Returns the exit code: kNotConverged when a posture did not solve,
/// kUsage when the case does not hold the joint at the angles asked (its bones are free).
int solved_sweep(const SweepArgs& args, const ir::Model& model, std::optional<ir::CaseId> which,
                 const runtime::CaseResult& solved, const runtime::Joint& joint,
                 std::span<const double> flexions, Session& session);

}  // namespace sinew::cli
