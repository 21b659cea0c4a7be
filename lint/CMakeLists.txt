# lint: the passes of `sinew check` over the verified IR (ir, support, and the wrap geometry
# shared with the runtime).
sinew_library(NAME lint
  SOURCES lint.cpp context.cpp suppress.cpp graph.cpp reach.cpp
          linalg.cpp dofs.cpp wrap_tangents.cpp
          orphan_node.cpp floating_part.cpp single_strand_node.cpp
          zero_rest_length.cpp unreachable_rest_length.cpp grounded_strand.cpp
          node_inside_surface.cpp unused_surface.cpp duplicate_element.cpp
          unused_definition.cpp mirror_symmetry.cpp stiffness_outlier.cpp
          empty_case.cpp mechanism.cpp implausible_magnitude.cpp
  DEPS sinew::ir sinew::support PRIVATE_DEPS sinew::geometry)
