// The runtime's entry point: solve one load case of a verified IR to equilibrium.
// Units: mm, N, rad. Results are keyed by IR ids; the runtime never sees spans.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "ir/model.hpp"

namespace sinew::runtime {

enum class SolverKind { newton, relax };

/// newton's sparse factorisation: automatic picks CHOLMOD's supernodal LL^T for large systems
/// with much fill (meshes) when sinew is built with SuiteSparse, else Eigen's simplicial LDL^T.
/// The other two force one backend (tests, benchmarks; supernodal falls back to simplicial
/// when CHOLMOD is absent).
enum class Factorization { automatic, simplicial, supernodal };

struct SolverOptions {
  SolverKind solver = SolverKind::newton;
  double threshold = 0.25;        ///< N: relax stops when every node's residual is below this
  double tolerance = 1e-9;        ///< N: newton stops when the largest residual is below this
  double under_relaxation = 0.5;  ///< relax: fraction of the computed displacement applied
  int max_iterations = 0;         ///< 0: the solver's default cap
  Factorization factorization = Factorization::automatic;  ///< newton only
};

/// unverified: the solver stopped as converged, but the independent check of the final state
/// (docs/physics.md, "What converged means") found it out of equilibrium. unstable: it is an
/// equilibrium, but a small displacement (`worst_node` along `free_direction`) lowers the
/// potential energy (docs/physics.md, "Stability").
enum class Status {
  converged,
  max_iterations,
  diverged,
  mechanism,
  non_finite,
  unverified,
  unstable
};

/// One strategy newton tried, in order (docs/physics.md, "When newton fails").
struct Attempt {
  std::string
      strategy;  ///< "newton", "stiff-limit", "continuation", "slack-continuation", "relax+newton"
  Status status = Status::converged;
  int iterations = 0;        ///< newton iterations, summed over stages
  int relax_iterations = 0;  ///< relax+newton: relax's iterations
  double residual = 0;       ///< N, at its end
  std::string detail;        ///< why it stopped, when it did not converge
};

struct SolveReport {
  Status status = Status::converged;
  SolverKind solver = SolverKind::newton;
  int iterations = 0;
  double residual = 0;        ///< N: largest residual force on any free coordinate at the end
  ir::NodeId worst_node;      ///< node with the largest residual (or the mechanism's node)
  ir::Vec3 free_direction{};  ///< mechanism: the direction the node can move freely in;
                              ///< unstable: the one that lowers the energy
  std::string detail;         ///< one line for a note ("stopped after 200000 iterations", ...)
  /// newton, converged above its tolerance because the residual is within the rounding floor
  /// of the forces at every node (docs/physics.md): that floor at `worst_node`, N; else 0.
  double floor = 0;
  /// newton, converged: nodes that carry no force (every element at them slack or at 0 N, no
  /// load), so their position is undetermined; held where the solve left them, not mechanisms.
  std::vector<ir::NodeId> unloaded;
  /// newton: the strategy that produced this result ("newton" when the direct solve did;
  /// the first one's when none succeeded) and every strategy tried, in order.
  std::string strategy;
  std::vector<Attempt> attempts;
  /// The independent check (docs/physics.md): the largest residual recomputed from the final
  /// positions with the reported tensions, N, and whether the result passed it.
  double checked_residual = 0;
  bool checked = false;
  bool converged() const { return status == Status::converged; }
};

struct ElementResult {
  double tension = 0;      ///< N, positive in tension, negative in compression, 0 slack
  double length = 0;       ///< mm, current path length (wrapped)
  double rest_length = 0;  ///< mm, L0 in this case (after length actuators)
  bool slack = false;
  double radius = 0;  ///< mm, cross-section radius now (constant-volume laws change it)
};

struct NodeResult {
  ir::Vec3 position{};  ///< mm
  std::optional<ir::Vec3>
      reaction;                     ///< N, support force (grounded, held, insertion, hinge, slider)
  std::optional<ir::Vec3> contact;  ///< N, force the surfaces apply (nodes with contacts)
};

/// One wrapped segment (element `element`, segment `segment`) over `surface`.
struct WrapResult {
  ir::ElementId element;
  uint32_t segment = 0;
  ir::SurfaceId surface;
  bool in_contact = false;
  double wrap_angle = 0;                 ///< rad
  ir::Vec3 tangent_in{}, tangent_out{};  ///< mm, where the path meets / leaves the surface
};

struct SurfaceResult {
  ir::Vec3 reaction{};  ///< N, total force the surface applies to the strands
};

/// What the solved geometry says about a strand and a surface (runtime/surface_check.hpp).
struct SurfaceFinding {
  enum class Kind : uint8_t {
    end_inside,    ///< an end of a wrapped segment is inside that surface: the wrap is ignored
    pass_through,  ///< a straight part of a segment runs inside a surface it does not wrap
    changed_side,  ///< a shortest-way wrap ended on the other side of the centre than it began
  };
  Kind kind = Kind::pass_through;
  ir::ElementId element;
  uint32_t segment = 0;
  ir::SurfaceId surface;
  ir::NodeId node;    ///< end_inside: the end node inside the surface
  double depth = 0;   ///< mm, how far inside (radius minus distance from centre / axis)
  double radius = 0;  ///< mm, the surface's radius
  /// pass_through: the segment does list this surface, but the path over its surfaces in
  /// order did not touch it (e.g. it overlaps the one before): the wrap was not honoured.
  bool listed = false;
  /// changed_side: the angle (deg) between the directions from the centre (axis) to the
  /// strand at the start and at the end (> 90), and whether it still wraps at the end.
  double turn_deg = 0;
  bool still_wrapped = false;
};

/// The derivative of one output at the equilibrium with respect to one parameter, by the
/// implicit function theorem (runtime/sensitivity.hpp; docs/physics.md, "Sensitivities").
struct Sensitivity {
  std::string output;     ///< "tension:AC" (N), "position:H.x" (mm), "reaction:G.y" (N)
  std::string parameter;  ///< a param's name, "force:EC" (N), "modulus:AC" (N/mm^2), "load:H.y" (N)
  std::string unit;       ///< the derivative's unit: output unit / parameter unit ("N/N", "mm/rad")
  double output_value = 0;           ///< the output at the equilibrium, its unit
  double parameter_value = 0;        ///< the parameter's value, its (internal) unit
  std::optional<double> derivative;  ///< nullopt: it does not exist or was not computed (reason)
  std::optional<double> elasticity;  ///< derivative * p / y; nullopt when p or y is 0
  std::string reason;                ///< why `derivative` is missing
};

struct SensitivityReport {
  /// Why none were computed (not converged, a singular stiffness, a slack switch ...); empty
  /// when `rows` holds every output against every parameter.
  std::string note;
  std::vector<Sensitivity> rows;
  int parameters = 0;  ///< how many parameters were differentiated
};

/// Results of one case; `elements`, `nodes`, `surfaces` are indexed like the IR's arrays.
struct CaseResult {
  std::string name;  ///< the case's name, or "default"
  SolveReport report;
  std::vector<ElementResult> elements;
  std::vector<NodeResult> nodes;
  std::vector<SurfaceResult> surfaces;
  std::vector<WrapResult> wraps;
  std::vector<SurfaceFinding> surface_findings;    ///< at the final positions, any status
  std::optional<SensitivityReport> sensitivities;  ///< only when asked for (sensitivity.hpp)
};

/// Solves case `which` (nullopt: the model's default, no case settings) of `model`.
/// Precondition: `model` passed ir::verify.
CaseResult solve_case(const ir::Model& model, std::optional<ir::CaseId> which,
                      const SolverOptions& options = {});

std::string_view to_string(SolverKind k);
std::string_view to_string(Status s);

}  // namespace sinew::runtime
