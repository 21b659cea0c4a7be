#include "lint/lint.hpp"

#include "lint/context.hpp"
#include "lint/rules.hpp"

namespace sinew::lint {

void run(const ir::Model& model, support::DiagnosticEngine& diags, const Options& options) {
  Context cx(model, diags, options.library_dirs);
  // Order does not matter for output (the engine sorts by source position); it follows the codes.
  check_orphan_nodes(cx);
  check_floating_parts(cx);
  check_single_strand_nodes(cx);
  check_zero_rest_length(cx);
  check_unreachable_rest_length(cx);
  check_grounded_strands(cx);
  check_nodes_inside_surfaces(cx);
  check_unused_surfaces(cx);
  check_duplicate_elements(cx);
  check_unused_definitions(cx);
  check_mirror_symmetry(cx);
  check_stiffness_outliers(cx);
  check_empty_cases(cx);
  check_mechanisms(cx);
  check_implausible_magnitudes(cx);
}

}  // namespace sinew::lint
