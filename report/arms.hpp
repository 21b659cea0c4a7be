// Moment arms and joint torques in the results (runtime/arms.hpp computes them): a table
// section and the JSON arrays `moment_arms` and `joint_torques` of a solved case.
// Units: mm, N mm; axes are unit vectors in the model's frame.
#pragma once
#include <string>

#include "ir/model.hpp"
#include "runtime/arms.hpp"
#include "runtime/solve.hpp"
#include "support/json_writer.hpp"

namespace sinew::cli {

/// The joint mechanics of solved case `c` (its point loads found by the case's name).
runtime::JointMechanics case_mechanics(const ir::Model& model, const runtime::CaseResult& c);

/// "moment arms (mm)": one row per strand that crosses a joint, one column per joint axis;
/// then "joint torques (N mm)". Empty when the model has no joint.
std::string mechanics_tables(const ir::Model& model, const runtime::JointMechanics& jm);

/// `moment_arms` and `joint_torques` (docs/cli.md).
void json_mechanics(support::JsonWriter& w, const ir::Model& model,
                    const runtime::JointMechanics& jm);

}  // namespace sinew::cli
