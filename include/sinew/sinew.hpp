// sinew's public C++ API: compile a model (from a file, a string or a Builder), read its
// diagnostics as values, solve its load cases, and keep a Solver for repeated solves with
// changed inputs. The only installed header; it needs nothing beyond the standard library.
//
// Units everywhere: lengths mm, forces N, moduli N/mm^2 (MPa), angles rad.
//
// Errors: compile_file / compile_string / Builder::build never throw for a mistake in the
// model: it is a Diagnostic in the returned Compilation. Calls that name an entity that does
// not exist (a node, an element, a case) throw sinew::Error, whose message names it; the only
// other exception is std::bad_alloc.
//
// Thread-safety: a Model is immutable after compilation; any number of threads may read it,
// solve it (Model::solve) and create Solvers from it at the same time. A Solver (and a
// Builder) is used by one thread at a time; different Solvers run in parallel.
#pragma once
#include <array>
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(SINEW_STATIC)
#define SINEW_API
#else
#define SINEW_API __attribute__((visibility("default")))
#endif

namespace sinew {

using Vec3 = std::array<double, 3>;

/// The library's version, e.g. "0.1.0".
SINEW_API std::string version();

/// A caller's mistake in using the API (an unknown node or case name, a wrong kind of
/// element for a setting). Never thrown for a mistake in a model's source.
class SINEW_API Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ---- diagnostics -------------------------------------------------------------------------

enum class Level { note, help, warning, error };

/// A place in a source: 1-based line and column (code points); `length` in code points.
struct Location {
  std::string file;
  int line = 0;
  int column = 0;
  int length = 0;
};

struct DiagnosticNote {
  Level level = Level::note;  ///< note or help
  std::string message;
  std::optional<Location> location;
};

/// A machine-applicable edit (docs/cli.md, `fixes`): replace the text at `location` by
/// `replacement`. Its message is also one of the diagnostic's help notes.
struct DiagnosticFix {
  std::string message;      ///< e.g. "did you mean `EC`?"
  Location location;        ///< the text to replace (length in code points)
  std::string replacement;  ///< what to put there
};

struct Diagnostic {
  std::string code;  ///< stable, e.g. "E0201"
  std::string name;  ///< kebab-case, e.g. "unknown-joint"
  Level level = Level::error;
  std::string message;
  std::optional<Location> location;   ///< the primary span; none for e.g. a missing file
  std::string label;                  ///< the primary span's label
  std::vector<DiagnosticNote> notes;  ///< notes and help lines ("did you mean ...")
  std::vector<DiagnosticFix> fixes;   ///< machine-applicable edits, in the order given
};

/// The diagnostics of one compile or solve, in source order, with the CLI's renderers.
class SINEW_API Diagnostics {
 public:
  Diagnostics();
  ~Diagnostics();
  Diagnostics(const Diagnostics&);
  Diagnostics& operator=(const Diagnostics&);
  Diagnostics(Diagnostics&&) noexcept;
  Diagnostics& operator=(Diagnostics&&) noexcept;

  const std::vector<Diagnostic>& all() const;
  size_t error_count() const;
  size_t warning_count() const;
  bool has_errors() const { return error_count() > 0; }

  /// The text rendering (source lines and carets, then "N errors, M warnings").
  std::string text(bool color = false) const;
  std::string json() const;   ///< CLI.md's diagnostics JSON
  std::string sarif() const;  ///< SARIF 2.1.0

  struct Impl;
  explicit Diagnostics(std::shared_ptr<const Impl> impl);

 private:
  std::shared_ptr<const Impl> impl_;
};

// ---- compiling ---------------------------------------------------------------------------

struct CompileOptions {
  std::map<std::string, std::string> params;    ///< param name -> value text, e.g. "40mm"
  std::map<std::string, std::string> variants;  ///< variant name -> choice
  std::vector<std::string> import_paths;        ///< searched after the importing file's folder
  std::vector<std::string> warnings;            ///< -W values: "error", "no-W1010", ...
  bool lint = false;                            ///< also run the lint passes (sinew check)
  size_t expansion_limit = 10'000'000;  ///< statements loops and instances may generate (E0320)
  size_t memory_limit_mib = 512;        ///< MiB of entities they may generate (E0320)
};

class Model;
class Solver;

/// What compiling produced: a model when there was no error, and every diagnostic.
struct Compilation {
  std::shared_ptr<const Model> model;  ///< null when an error was reported
  Diagnostics diagnostics;
  explicit operator bool() const { return model != nullptr; }
};

/// Compiles the file at `path` (imports resolved from its folder, then `import_paths`).
SINEW_API Compilation compile_file(const std::string& path, const CompileOptions& options = {});
/// Compiles `text`; `name` is the file name diagnostics show (relative imports resolve from
/// the working directory).
SINEW_API Compilation compile_string(const std::string& text, const std::string& name = "<string>",
                                     const CompileOptions& options = {});

// ---- results -----------------------------------------------------------------------------

struct Attempt {
  std::string strategy;  ///< "newton", "stiff-limit", "continuation", "relax+newton"
  std::string status;    ///< as SolveReport::status
  int iterations = 0;
  double residual = 0;  ///< N
  std::string detail;
};

struct SolveReport {
  /// converged, max_iterations, diverged, mechanism, non_finite, unverified, unstable
  std::string status;
  std::string solver;    ///< "newton" or "relax"
  std::string strategy;  ///< newton: the strategy that produced the result
  int iterations = 0;
  double residual = 0;          ///< N, the largest residual force on a free coordinate
  double checked_residual = 0;  ///< N, recomputed by the independent check
  bool checked = false;         ///< the independent check passed
  std::string worst_node;       ///< where the residual is largest (or the mechanism)
  std::string detail;           ///< why it stopped, when it did not converge
  std::vector<Attempt> attempts;
};

struct ElementResult {
  std::string name;
  std::string kind;        ///< bone, muscle, tendon, pulley, ligament
  double tension = 0;      ///< N, positive in tension, negative in compression
  double length = 0;       ///< mm, current path length (wrapped)
  double rest_length = 0;  ///< mm
  bool slack = false;
};

struct NodeResult {
  std::string name;
  Vec3 position{};               ///< mm
  std::optional<Vec3> reaction;  ///< N, support force (grounded, insertion, hinge, slider)
  std::optional<Vec3> contact;   ///< N, force surfaces apply to the node
};

/// A strand's moment arm about one axis of a joint (docs/physics.md, "Moment arms"): a joint is
/// a node where exactly two bones end; r = -dL/dtheta when the distal side turns about `axis`
/// through the joint, exact. Only strands (not bones) that cross the joint are listed.
struct MomentArm {
  std::string element;
  std::string joint;      ///< the joint's node
  std::string axis_name;  ///< "flexion"; ball joints also "abduction" and "rotation"
  Vec3 axis{};            ///< unit, the model's frame
  double moment_arm = 0;  ///< mm, > 0 when the tension turns the joint the positive way
};

/// The moment of the strands that cross a joint about one of its axes.
struct JointTorque {
  std::string joint;
  std::string axis_name;
  Vec3 axis{};
  double torque = 0;  ///< N mm, the sum of T r over the strands crossing the joint
  double other = 0;   ///< N mm, loads, supports, contacts and bones on the distal side
};

/// The derivative of one output at the equilibrium with respect to one parameter, by the
/// implicit function theorem (docs/physics.md, "Sensitivities"; SolveOptions::sensitivities).
struct Sensitivity {
  std::string output;     ///< "tension:AC" (N), "position:H.x" (mm), "reaction:G.y" (N)
  std::string parameter;  ///< a param's name, "force:EC" (N), "modulus:AC" (N/mm^2), "load:H.y" (N)
  std::string unit;       ///< output unit / parameter's internal unit, e.g. "N/N", "mm/rad"
  std::optional<double> derivative;  ///< nullopt where it does not exist (see reason)
  std::optional<double> elasticity;  ///< derivative * p / output; nullopt when either is 0
  double output_value = 0;           ///< the output at the equilibrium
  double parameter_value = 0;        ///< the parameter's value (internal unit: mm, N, rad, ...)
  std::string reason;                ///< why derivative is missing
};

/// One load case solved. `elements` and `nodes` are in the model's order.
struct SINEW_API Result {
  std::string case_name;  ///< the case's name, or "default"
  bool converged = false;
  SolveReport report;
  std::vector<ElementResult> elements;
  std::vector<NodeResult> nodes;
  std::vector<MomentArm> moment_arms;      ///< empty when not converged or without joints
  std::vector<JointTorque> joint_torques;  ///< one per joint and axis
  /// With SolveOptions::sensitivities (Model::solve only): every tension, position and
  /// reaction against every param, muscle force, modulus and load component.
  std::vector<Sensitivity> sensitivities;
  std::string sensitivities_note;  ///< why there are none (not converged, unloaded nodes ...)
  Diagnostics diagnostics;  ///< S7001 (not converged), S7004, S7010, ... pointing at the source

  /// Tension of element `name`, N; throws Error for an unknown name.
  double tension(const std::string& name) const;
  const NodeResult& node(const std::string& name) const;
  const ElementResult& element(const std::string& name) const;
};

struct SolveOptions {
  std::string case_name;          ///< empty: the first case (or the model as written)
  std::string solver = "newton";  ///< "newton" or "relax"
  double tolerance = 1e-9;        ///< N, newton's stopping residual
  double threshold = 0.25;        ///< N, relax's stopping residual
  int max_iterations = 0;         ///< 0: the solver's default cap
  /// Solver only: start each solve from the last equilibrium. Where a model has several
  /// equilibria (a strand that may wrap either way, contact that may engage or not) a warm
  /// start may find a different one than a solve from the start geometry; false: every
  /// solve starts from the start geometry (still reusing the set-up).
  bool warm_start = true;
  /// Model::solve only (newton): also Result::sensitivities. Each param costs two compiles.
  bool sensitivities = false;
  /// Result::moment_arms and joint_torques (converged results of models with joints). false
  /// leaves them empty: on the extensor model they are ~60 % of a kept Solver's solve (CPU).
  bool joint_mechanics = true;
};

// ---- the model ---------------------------------------------------------------------------

struct NodeInfo {
  std::string name;
  std::string kind;  ///< free, grounded, hinge, slider, insertion
  Vec3 position{};   ///< start position, mm
};

struct ElementInfo {
  std::string name;
  std::string kind;               ///< bone, muscle, tendon, pulley, ligament
  std::string law;                ///< linear, tension_linear, toe_linear, ..., force_source, hill
  std::vector<std::string> path;  ///< node names
  double rest_length = 0;         ///< mm
  double modulus = 0;             ///< N/mm^2
  double radius = 0;              ///< mm
};

struct ParamInfo {
  std::string name;
  double value = 0;  ///< internal units (mm, N, rad, N/mm^2)
  std::string unit;
};

/// A compiled, verified model. Immutable; share it between threads freely.
class SINEW_API Model {
 public:
  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  const std::vector<NodeInfo>& nodes() const;
  const std::vector<ElementInfo>& elements() const;
  std::vector<std::string> cases() const;  ///< empty: solved once as "default"
  std::vector<ParamInfo> params() const;
  /// variant name -> the chosen choice
  std::map<std::string, std::string> variants() const;
  const Diagnostics& diagnostics() const;  ///< warnings of the compile (and lint)

  /// The IR in its stable text form (`sinew ir`).
  std::string ir_text() const;

  /// Solves one case. Throws Error for an unknown case name; a solver failure is a Result
  /// with converged = false and an S7001-style diagnostic.
  Result solve(const SolveOptions& options = {}) const;
  /// Every case, in order (the model as written when it has none).
  std::vector<Result> solve_all(const SolveOptions& options = {}) const;

  struct Impl;
  explicit Model(std::unique_ptr<Impl> impl);
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// ---- the kept solver ---------------------------------------------------------------------

/// One case of a model, set up once (packed model, sparsity pattern, ordering, symbolic
/// factorisation) and solved again and again after changed inputs, each solve warm-started
/// from the last equilibrium. A warm solve that fails the independent check falls back to the
/// whole strategy ladder from the start geometry, so a kept solve is exactly as trustworthy as
/// Model::solve. Changes accumulate until reset().
class SINEW_API Solver {
 public:
  Solver(std::shared_ptr<const Model> model, const SolveOptions& options = {});
  ~Solver();
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;

  /// The external point load on `node`, N (replaces the case's load there).
  void set_load(const std::string& node, const Vec3& force);
  /// A force-source muscle's force, N.
  void set_force(const std::string& muscle, double newtons);
  /// A length-actuator muscle's rest length, mm.
  void set_length(const std::string& muscle, double mm);
  /// A Hill muscle's activation, 0..1.
  void set_activation(const std::string& muscle, double activation);
  /// Any element's rest length L0, mm.
  void set_rest_length(const std::string& element, double mm);
  /// An element's Young's modulus E, N/mm^2 (laws with an EA: linear, tension_linear,
  /// toe_linear, length_actuator).
  void set_modulus(const std::string& element, double n_per_mm2);
  /// A grounded node's position, mm.
  void set_position(const std::string& grounded_node, const Vec3& mm);
  /// A param's value in its internal unit: the model is compiled again with it; when the
  /// network keeps its shape (same nodes, elements, paths, wraps) the kept set-up is reused
  /// and other changes are kept, else Error is thrown and the solver is unchanged.
  void set_param(const std::string& name, const std::string& value_text);
  /// Back to the compiled case's values (the last equilibrium is kept as the warm start).
  void reset();

  Result solve();
  /// How many solves were accepted from the kept set-up (warm-started from the last
  /// equilibrium unless warm_start is false) / needed the full ladder (for benchmarks).
  int warm_solves() const;
  int cold_solves() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ---- the builder -------------------------------------------------------------------------

/// Describes a model programmatically. build() writes it as a sinew script (source()) and
/// compiles it, so its diagnostics name the caller's entities and point into that script.
class SINEW_API Builder {
 public:
  Builder();
  ~Builder();
  Builder(Builder&&) noexcept;
  Builder& operator=(Builder&&) noexcept;

  /// kind: "free" or "grounded" (hinge() and slider() take an axis). radius: joint radius, mm
  /// (> 0; used for contact clearance and by the legacy format).
  Builder& node(const std::string& name, const Vec3& position_mm, const std::string& kind = "free",
                double radius_mm = 1);
  Builder& hinge(const std::string& name, const Vec3& position_mm, const Vec3& axis);
  Builder& slider(const std::string& name, const Vec3& position_mm, const Vec3& axis);
  /// An insertion at parameter t (0..1) along bone `bone`.
  Builder& insertion(const std::string& name, const std::string& bone, double t);

  /// A bone (linear law, carries compression) between two nodes.
  Builder& bone(const std::string& name, const std::string& a, const std::string& b,
                double modulus_n_per_mm2 = 17000, double radius_mm = 1);
  /// A strand along `path` (kind tendon, ligament or pulley): tension-linear, rest length mm
  /// (0: its start length), modulus N/mm^2, radius mm; `wraps` one surface name per segment
  /// ("" for none) or empty.
  Builder& strand(const std::string& name, const std::vector<std::string>& path,
                  double rest_length_mm, double modulus_n_per_mm2, double radius_mm,
                  const std::string& kind = "tendon", const std::vector<std::string>& wraps = {});
  /// A force-source muscle from `origin` to `insertion` pulling with `force_n` N.
  Builder& muscle(const std::string& name, const std::string& origin, const std::string& insertion,
                  double force_n);
  Builder& sphere(const std::string& name, const Vec3& center_mm, double radius_mm);
  /// A fixed cylinder through `point` along `axis`.
  Builder& cylinder(const std::string& name, const Vec3& point_mm, const Vec3& axis,
                    double radius_mm);
  /// A point load on `node`, N, in the default case.
  Builder& load(const std::string& node, const Vec3& force_n);

  /// The script written so far.
  std::string source() const;
  Compilation build(const CompileOptions& options = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sinew
