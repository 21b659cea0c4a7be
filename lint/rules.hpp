// The lint rules, one function (and one file) each. Each reads the verified model through the
// Context and reports findings with its own code; none modifies the model.
#pragma once
#include "lint/context.hpp"

namespace sinew::lint {

void check_orphan_nodes(Context& cx);             // W1001  orphan_node.cpp
void check_floating_parts(Context& cx);           // W1002  floating_part.cpp
void check_single_strand_nodes(Context& cx);      // W1003  single_strand_node.cpp
void check_zero_rest_length(Context& cx);         // W1004  zero_rest_length.cpp
void check_unreachable_rest_length(Context& cx);  // W1005  unreachable_rest_length.cpp
void check_grounded_strands(Context& cx);         // W1006  grounded_strand.cpp
void check_nodes_inside_surfaces(Context& cx);    // W1007  node_inside_surface.cpp
void check_unused_surfaces(Context& cx);          // W1008  unused_surface.cpp
void check_duplicate_elements(Context& cx);       // W1009  duplicate_element.cpp
void check_unused_definitions(Context& cx);       // W1010-W1012  unused_definition.cpp
void check_mirror_symmetry(Context& cx);          // W1013  mirror_symmetry.cpp
void check_stiffness_outliers(Context& cx);       // W1014  stiffness_outlier.cpp
void check_empty_cases(Context& cx);              // W1015  empty_case.cpp
void check_mechanisms(Context& cx);               // W1016  mechanism.cpp
void check_implausible_magnitudes(Context& cx);   // W1019  implausible_magnitude.cpp

}  // namespace sinew::lint
