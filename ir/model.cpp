#include "ir/model.hpp"

namespace sinew::ir {

std::optional<NodeId> Model::find_node(std::string_view name) const {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == name) return NodeId(static_cast<int32_t>(i));
  return std::nullopt;
}

std::optional<ElementId> Model::find_element(std::string_view name) const {
  for (size_t i = 0; i < elements.size(); ++i)
    if (elements[i].name == name) return ElementId(static_cast<int32_t>(i));
  return std::nullopt;
}

std::string_view to_string(NodeKind k) {
  switch (k) {
    case NodeKind::free: return "free";
    case NodeKind::grounded: return "grounded";
    case NodeKind::hinge: return "hinge";
    case NodeKind::slider: return "slider";
    case NodeKind::insertion: return "insertion";
  }
  return "?";
}

std::string_view to_string(ElementKind k) {
  switch (k) {
    case ElementKind::bone: return "bone";
    case ElementKind::muscle: return "muscle";
    case ElementKind::tendon: return "tendon";
    case ElementKind::pulley: return "pulley";
    case ElementKind::ligament: return "ligament";
  }
  return "?";
}

std::string_view to_string(LawKind k) {
  switch (k) {
    case LawKind::linear: return "linear";
    case LawKind::tension_linear: return "tension_linear";
    case LawKind::toe_linear: return "toe_linear";
    case LawKind::exponential: return "exponential";
    case LawKind::table: return "table";
    case LawKind::force_source: return "force_source";
    case LawKind::length_actuator: return "length_actuator";
    case LawKind::hill: return "hill";
  }
  return "?";
}

std::string_view to_string(SurfaceKind k) { return k == SurfaceKind::sphere ? "sphere" : "cylinder"; }
std::string_view to_string(ProblemMode m) { return m == ProblemMode::forces ? "forces" : "posture"; }

}  // namespace sinew::ir
