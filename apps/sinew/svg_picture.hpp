// SVG pictures drawn by the tool itself: a solved network over its bones (dorsal and lateral
// projections, strands coloured and labelled by tension), a bar chart of the comparison
// table (both models against the paper), and a posture sweep's moment arms and excursions
// (`sinew sweep --format svg`). Pure functions: text out, nothing written.
#pragma once
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "apps/sinew/compare_table.hpp"
#include "ir/model.hpp"
#include "runtime/excursion.hpp"
#include "runtime/solve.hpp"

namespace sinew::cli::svg {

/// A solved case of `model` as an SVG: left the dorsal view (looking down -z: x to the right,
/// radial +y up), right the lateral view from the radial side (x to the right, dorsal +z up).
/// Bones (bone elements, anchored cylinders) are grey bars of their diameter, spheres grey
/// discs, strands coloured from pale (0 N) to dark red (the largest tension), slack strands
/// dashed grey; every strand is labelled with its name and tension in N. Positions in mm.
std::string render_network(const ir::Model& model, const runtime::CaseResult& result,
                           std::string_view title);

/// The comparison table as grouped bars, one panel per case: for each element the simulated
/// Model 1 and Model 2 tensions (solid) beside the published ones (hatched lighter), in N.
std::string render_chart(const compare::Table& table, std::string_view title);

/// A posture sweep (`sinew sweep --format svg`): moment arm (mm, top) and excursion (mm,
/// middle) and, for a re-solved sweep (rows with tensions), tension (N, bottom) against the
/// flexion of `joint` (deg), a line and a legend entry per strand. Each
/// point carries its numbers (`data-flexion-deg`, `data-value`), each panel its axis ranges.
std::string render_sweep(const ir::Model& model, std::string_view joint,
                         const std::vector<runtime::ExcursionRow>& rows, std::string_view title);

/// A sweep's flexion (rad) in deg, rounded to 1e-9 deg: the angles the user wrote (`30`, not
/// `29.999999999999996`, the round trip through radians).
inline double sweep_degrees(double rad) {
  return std::round(rad * (180 / std::numbers::pi) * 1e9) / 1e9 + 0.0;  // + 0.0: never -0
}

/// Colour of a tension (N) on the scale 0..max: "#rrggbb".
std::string tension_colour(double tension, double max_tension);

/// `s` with the XML specials (<, >, &, ") escaped, for SVG text and attribute values.
std::string escape(std::string_view s);

}  // namespace sinew::cli::svg
