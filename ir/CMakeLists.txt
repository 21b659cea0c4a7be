# ir: the network IR, its verifier, printer, JSON form and lint passes. Depends on support only.
sinew_library(NAME ir
  SOURCES model.cpp verify.cpp print.cpp json.cpp
  DEPS sinew::support)

# Lint passes: a separate target over the same IR (still only ir + support).
sinew_library(NAME lint
  SOURCES lint/lint.cpp lint/context.cpp lint/suppress.cpp lint/graph.cpp lint/reach.cpp
          lint/linalg.cpp lint/dofs.cpp lint/wrap_tangents.cpp
          lint/orphan_node.cpp lint/floating_part.cpp lint/single_strand_node.cpp
          lint/zero_rest_length.cpp lint/unreachable_rest_length.cpp lint/grounded_strand.cpp
          lint/node_inside_surface.cpp lint/unused_surface.cpp lint/duplicate_element.cpp
          lint/unused_definition.cpp lint/mirror_symmetry.cpp lint/stiffness_outlier.cpp
          lint/empty_case.cpp lint/mechanism.cpp
  DEPS sinew::ir sinew::support)
