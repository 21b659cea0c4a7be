// SVG pictures drawn by the tool itself: a solved network over its bones (dorsal and lateral
// projections, strands coloured and labelled by tension), and a bar chart of the comparison
// table (both models against the paper). Pure functions: text out, nothing written.
#pragma once
#include <string>
#include <string_view>

#include "apps/sinew/compare_table.hpp"
#include "ir/model.hpp"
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

/// Colour of a tension (N) on the scale 0..max: "#rrggbb".
std::string tension_colour(double tension, double max_tension);

/// `s` with the XML specials (<, >, &, ") escaped, for SVG text and attribute values.
std::string escape(std::string_view s);

}  // namespace sinew::cli::svg
