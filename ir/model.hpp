// The network IR: flat, typed arrays of nodes, elements, surfaces and load cases referring to
// each other by dense ids, with names and provenance beside them. No syntax survives here.
// Internal units: length mm, force N, axial stiffness EA in N (per unit strain), modulus in
// N/mm^2 (MPa), angle rad.
#pragma once
#include <array>
#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ir/frames.hpp"
#include "support/source.hpp"

namespace sinew::ir {

/// A typed dense index; distinct tags do not convert into each other.
template <class Tag>
struct Id {
  int32_t value = -1;
  constexpr Id() = default;
  constexpr explicit Id(int32_t v) : value(v) {}
  constexpr bool valid() const { return value >= 0; }
  constexpr size_t index() const { return static_cast<size_t>(value); }
  friend constexpr auto operator<=>(Id, Id) = default;
};
using NodeId = Id<struct NodeTag>;
using ElementId = Id<struct ElementTag>;
using SurfaceId = Id<struct SurfaceTag>;
using CaseId = Id<struct CaseTag>;
using ProvId = Id<struct ProvTag>;

using Vec3 = std::array<double, 3>;

/// Where an entity was written and how it was reached (innermost frame first, shared with
/// the other entities of its context: see frames.hpp).
struct Provenance {
  support::Span span;  ///< the statement that created the entity
  Frames frames;
};

enum class NodeKind : uint8_t {
  free,       ///< 3 free coordinates
  grounded,   ///< fixed; reaction reported
  hinge,      ///< moves in the plane through its start position normal to `axis`
  slider,     ///< moves along `axis` through its start position
  insertion,  ///< x = (1 - t) a + t b on bone `bone` (a, b the bone's end nodes)
};

struct Node {
  std::string name;        ///< as the user wrote it, with instance/index path (`radial.A`, `J[3]`)
  NodeKind kind = NodeKind::free;
  Vec3 position{};         ///< start position, mm
  double radius = 0;       ///< joint radius, mm (legacy `R`)
  Vec3 axis{};             ///< hinge normal or slider direction (unit); zero = derive from links
  /// The flexion axis declared for a ball joint at this node (`flexion=(x, y, z)`, unit);
  /// zero: derived from the bones (runtime/arms.hpp, docs/physics.md "Moment arms").
  Vec3 flexion{};
  std::optional<ElementId> bone;      ///< insertion: the bone element
  double t = 0;            ///< insertion: parameter along the bone, 0..1
  std::vector<SurfaceId> contacts;  ///< surfaces this node may not enter (unilateral)
  ProvId prov;
};

enum class ElementKind : uint8_t { bone, muscle, tendon, pulley, ligament };

enum class LawKind : uint8_t {
  linear,           ///< T = EA (l - L0) / L0, both signs (bones)
  tension_linear,   ///< max(0, linear)
  toe_linear,       ///< exponential toe up to strain params[0], then linear (EXTENSOR.md §6)
  exponential,      ///< T = params[0] (exp(params[1] e) - 1) for e > 0
  table,            ///< piecewise-linear (strain, tension N) points, 0 below the first
  force_source,     ///< T = the case's force whatever the length (muscle)
  length_actuator,  ///< tension_linear about a rest length the case may change (muscle)
  hill,             ///< activation x force-length + passive (params: F_max N, L_opt mm, width, passive k)
};

/// A constitutive law. EA is the axial stiffness in N per unit strain.
struct Law {
  LawKind kind = LawKind::tension_linear;
  double ea = 0;                        ///< N
  std::vector<double> params;           ///< law-specific, units in the LawKind comment
  std::vector<std::array<double, 2>> points;  ///< table law: (strain, tension N), strain ascending
  bool constant_volume = false;         ///< radius r = r0 sqrt(L0 / l)
};

/// One wrap of a path segment over a surface. `segment` i spans path[i] -> path[i+1].
struct Wrap {
  uint32_t segment = 0;
  SurfaceId surface;
  int8_t side = 0;  ///< 0: shortest path; +1 / -1: force the side (about the surface axis)
};

struct Element {
  std::string name;
  ElementKind kind = ElementKind::tendon;
  std::vector<NodeId> path;  ///< >= 2 nodes; inner nodes are frictionless via points
  double rest_length = 0;    ///< L0, mm
  double modulus = 0;        ///< E, N/mm^2 (legacy K in Pa / 1e6)
  double radius = 0;         ///< cross-section radius, mm
  Law law;
  std::vector<Wrap> wraps;
  ProvId prov;
};

enum class SurfaceKind : uint8_t { sphere, cylinder };

/// A sphere or an infinite cylinder. Anchored surfaces move with nodes: a sphere with
/// `anchor_a` at its centre; a cylinder along `anchor_a -> anchor_b` (a bone's axis).
struct Surface {
  std::string name;
  SurfaceKind kind = SurfaceKind::sphere;
  Vec3 center{};   ///< mm (fixed surfaces)
  Vec3 axis{};     ///< cylinder axis, unit
  double radius = 0;  ///< mm
  std::optional<NodeId> anchor_a, anchor_b;
  ProvId prov;
};

struct PointLoad {
  NodeId node;
  Vec3 force{};  ///< N
};

/// What a case does to one muscle: a force (force sources), a rest length (length actuators),
/// an activation (Hill). Unset fields keep the element's default.
struct MuscleSetting {
  ElementId element;
  std::optional<double> force;        ///< N
  std::optional<double> rest_length;  ///< mm
  std::optional<double> activation;   ///< 0..1
};

enum class ProblemMode : uint8_t {
  posture,  ///< paper mode (i), and the default: solve as written, every non-grounded node
            ///< moves as its kind allows (the skeleton too); report the new posture
  forces,   ///< paper mode (ii): additionally hold every node a bone touches (reactions
            ///< reported), report tensions and forces at insertions and joints
};

struct LoadCase {
  std::string name;
  ProblemMode mode = ProblemMode::posture;
  std::vector<MuscleSetting> muscles;
  std::vector<PointLoad> loads;
  ProvId prov;
};

/// A `param` value after overrides, for batch runs and reports.
struct Param {
  std::string name;
  double value = 0;   ///< internal units
  std::string unit;   ///< the unit it is printed in ("mm", "N", "" ...)
  ProvId prov;
  bool used = true;   ///< false: never referenced by the model (lint W1010); set by the frontend
  double scale = 1;   ///< internal units per `unit` (cm: 10): value / scale is the value as written
};

/// A named variant and its choices, with the one chosen for this compile.
struct Variant {
  std::string name;
  std::vector<std::string> choices;
  std::string chosen;
  ProvId prov;
  bool used = true;  ///< false: no statement depends on its choice (lint W1012); set by the frontend
};

/// A submodel definition, kept only so that lint can report one that is never instantiated.
struct Submodel {
  std::string name;
  ProvId prov;         ///< the definition
  bool used = true;    ///< false: never instantiated (lint W1011); set by the frontend
};

/// A mirror applied by the frontend: the plane and the pairs it produced (original, image),
/// so that lint can check the pair is still symmetric after later edits (W1013).
struct Mirror {
  std::string name;     ///< e.g. the instance name `ulnar`
  Vec3 plane_point{};   ///< a point of the mirror plane, mm
  Vec3 plane_normal{};  ///< unit normal of the plane
  std::vector<std::array<NodeId, 2>> nodes;        ///< (original, mirrored image)
  std::vector<std::array<ElementId, 2>> elements;  ///< (original, mirrored image)
  ProvId prov;          ///< the mirror statement
};

struct Model {
  std::string source;  ///< path of the root file
  std::vector<Node> nodes;
  std::vector<Element> elements;
  std::vector<Surface> surfaces;
  std::vector<LoadCase> cases;       ///< empty: solved once as case `default`
  std::vector<ElementId> reports;    ///< elements to report; empty = all
  std::vector<Param> params;
  std::vector<Variant> variants;
  std::vector<Provenance> provenance;
  std::vector<Submodel> submodels;  ///< definitions seen (for the unused-submodel lint)
  std::vector<Mirror> mirrors;      ///< mirrors applied (for the mirror-symmetry lint)

  const Node& node(NodeId id) const { return nodes.at(id.index()); }
  const Element& element(ElementId id) const { return elements.at(id.index()); }
  const Surface& surface(SurfaceId id) const { return surfaces.at(id.index()); }
  const Provenance& prov(ProvId id) const { return provenance.at(id.index()); }
  std::optional<NodeId> find_node(std::string_view name) const;
  std::optional<ElementId> find_element(std::string_view name) const;
};

std::string_view to_string(NodeKind k);
std::string_view to_string(ElementKind k);
std::string_view to_string(LawKind k);
std::string_view to_string(SurfaceKind k);
std::string_view to_string(ProblemMode m);

/// True for kinds that pull only (tendon, ligament, pulley, muscle).
inline bool pulls_only(ElementKind k) { return k != ElementKind::bone; }

}  // namespace sinew::ir
