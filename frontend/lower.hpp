// PRIVATE to frontend/: the elaborator that walks syntax statements (unrolling loops, taking
// `if` branches, instantiating submodels) and lowers them to ir::Model. References to nodes,
// elements and surfaces are resolved at the end, so a netlist may name a joint before the line
// that defines it; values (let, param) must be defined before use.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <map>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "frontend/compile.hpp"
#include "frontend/eval.hpp"
#include "grammar/syntax.hpp"
#include "ir/model.hpp"

namespace sinew::frontend {

/// A name as written (`J[3]`, `radial.A`), with the span of its reference.
struct NameRef {
  std::string key;
  support::Span span;
};

/// A definition in one namespace (joints/nodes, links/elements, surfaces). A statement with an
/// error still defines its name (so later uses are not reported as unknown) with id -1: there
/// is no entity behind it, and a reference to it is dropped silently.
struct Defined {
  int32_t id = -1;
  support::Span span;
};

/// A reference to resolve once every statement is lowered.
struct Pending {
  enum Slot {
    element_path,
    insertion_bone,
    wrap_surface,
    node_contact,
    surface_anchor,
    case_muscle,
    case_load,
    report
  } slot;
  NameRef ref;
  int32_t owner = -1;  ///< element / node / surface / case index
  int32_t index = -1;  ///< position inside the owner's list
  ir::Frames context;  ///< the frames it was made in, innermost first (shared, see frames.hpp)
};

/// The positional arguments of a statement, in order; the usual few are stored inline (no
/// heap allocation for a netlist line).
class Positional {
 public:
  explicit Positional(const syntax::Stmt& s);
  Positional(const Positional&) = delete;
  Positional& operator=(const Positional&) = delete;
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const syntax::Arg* operator[](size_t i) const { return data()[i]; }
  const syntax::Arg* back() const { return data()[size_ - 1]; }
  const syntax::Arg* const* begin() const { return data(); }
  const syntax::Arg* const* end() const { return data() + size_; }

 private:
  static constexpr size_t kInline = 8;
  const syntax::Arg* const* data() const { return size_ <= kInline ? inline_ : heap_.data(); }
  const syntax::Arg* inline_[kInline] = {};
  std::vector<const syntax::Arg*> heap_;
  size_t size_ = 0;
};

/// A MIRROR statement, applied in finish() once every statement is lowered.
struct MirrorRequest {
  NameRef image, source;
  ir::Vec3 normal{}, point{};  ///< unit normal; a point of the plane (mm)
  /// `swap=(P, Q, ...)`: outside nodes paired as each other's images (P <-> Q, ...).
  std::vector<NameRef> swaps;
  support::Span span;
};

/// The canonical form of a path, or its lexical normal form when it has none (imports.cpp).
std::string canonical_path(const std::filesystem::path& p);
/// ": <strerror>" for a failed read, or "" when the reason is unknown (compile.cpp).
std::string read_error_reason(int error_number);

class Lowerer {
 public:
  Lowerer(support::SourceManager& sm, support::DiagnosticEngine& diags, const CompileOptions& opt,
          ir::Model& model);

  void lower_file(const syntax::File& file);
  /// Resolves pending references and checks what needs the whole model (self loops).
  void finish();

 private:
  // arguments.cpp
  bool check_repeated_keys(const syntax::Stmt& s);
  bool reject_flags(const syntax::Stmt& s);
  bool check_unit_words(const syntax::Stmt& s, size_t max_positional);
  // statements.cpp
  void stmts(const std::vector<syntax::Stmt>& body);
  void stmt(const syntax::Stmt& s);
  void let_or_param(const syntax::Stmt& s);
  void for_loop(const syntax::Stmt& s);
  void if_block(const syntax::Stmt& s);
  void mark_defined_broken(const std::vector<syntax::Stmt>& body);
  void decl(const syntax::Stmt& s);
  void override_param(const syntax::Stmt& s, Value& value, const std::string& unit);
  // language.cpp: the statements beyond the legacy netlist
  void variant(const syntax::Stmt& s);
  void case_block(const syntax::Stmt& s);
  std::optional<std::string> case_name(const syntax::Expr& e);
  void command(const syntax::Stmt& s);
  void submodel_def(const syntax::Stmt& s);
  void instance(const syntax::Stmt& s, const NameRef& name);
  void mirror(const syntax::Stmt& s, const NameRef& name);
  bool mirror_request(const syntax::Stmt& s, const NameRef& name);
  void surface(const syntax::Stmt& s, const NameRef& name, bool sphere);
  bool make_surface(const syntax::Stmt& s, const NameRef& name, bool sphere);
  void apply_mirror(const MirrorRequest& r);
  bool mirror_bone_cylinders(const MirrorRequest& r,
                             const std::unordered_map<int32_t, int32_t>& surface_map);
  bool check_swaps(const std::vector<NameRef>& swaps, const std::string& source);
  int swap_partner(const MirrorRequest& r, const std::string& key) const;
  void record_swaps(const MirrorRequest& r, const std::vector<bool>& used, ir::Mirror& record);
  void import(const syntax::Stmt& s);
  std::optional<std::string> find_import(const syntax::Expr& what);
  void lower_stmts_of(const syntax::File& file);
  // links.cpp: the parts of a link statement beyond `Ja Jb L K R`
  /// `x` or `(x, y, ...)`: names of nodes (resolved later), each described as `what`.
  bool node_refs(const syntax::Arg& a, std::string_view what, std::vector<NameRef>& out);
  bool via_refs(const syntax::Arg& a, std::vector<NameRef>& path);
  bool contact_refs(const syntax::Arg& a, std::vector<NameRef>& out);
  void wrap_refs(const syntax::Arg& a, ir::Element& e, int32_t element);
  bool apply_law(const syntax::Arg& a, ir::Element& e);
  const NameRef* port_binding(const std::string& name) const;
  // nodes_elements.cpp
  void joint(const syntax::Stmt& s, const NameRef& name);
  void link(const syntax::Stmt& s, const NameRef& name, ir::ElementKind kind);
  bool insertion_form(const syntax::Stmt& s, const Positional& pos, const syntax::Arg* bone);
  bool apply_node_flags(const syntax::Stmt& s, ir::Node& n);
  bool apply_flexion(const syntax::Arg& a, bool insertion, ir::Node& n);
  // names.cpp
  std::optional<NameRef> name_of(const syntax::Expr& e);
  std::optional<NameRef> node_ref(const syntax::Expr& e, std::string_view what);
  bool define(std::unordered_map<std::string, Defined>& ns, const NameRef& name, int32_t id,
              std::string_view what);
  /// E0308 when a value (let, param, variant, loop variable, submodel parameter) would be
  /// named `name`: a built-in word, or (`entities`) a joint, link or surface of this scope.
  bool check_value_name(const std::string& name, support::Span at, bool entities = true);
  /// E0370 unless `s` (a param or a variant: `what`) is at the top level of a file.
  bool check_top_level(const syntax::Stmt& s, const char* what);
  ir::ProvId provenance(support::Span span);
  void defer(Pending::Slot slot, NameRef ref, int32_t owner, int32_t index);
  void resolve(const Pending& p);
  /// Is `key` (or the instance or array it belongs to: `radial` of `radial.AF`, `N` of
  /// `N[2]`) a name whose definition failed with an error already reported?
  bool broken(const std::string& key) const;
  using NameSpace = std::unordered_map<std::string, Defined>;
  /// What `key` is when it is defined in another namespace than `wanted` (nullptr if not).
  const char* other_kind(const std::string& key, const NameSpace* wanted) const;
  support::Span other_span(const std::string& key) const;
  /// Whether `element` is a BONE; an error at `ref` otherwise (`what` lies along it).
  bool is_bone(int32_t element, const NameRef& ref, std::string_view what);
  void check_insertions();
  void check_muscle_setting(const ir::MuscleSetting& setting, const NameRef& ref);
  /// E0371 when case `owner` already set this muscle's force, length or activation.
  void check_repeated_setting(const ir::MuscleSetting& setting, int32_t owner,
                              const NameRef& ref);
  /// `form` is the statement's form for the error note; `{KIND}` in it stands for the kind
  /// word in upper case (built only when there is an error).
  bool check_args(const syntax::Stmt& s, size_t min_positional, size_t max_positional,
                  std::initializer_list<std::string_view> keys, std::string_view form);
  Positional positional(const syntax::Stmt& s) const { return Positional(s); }
  const syntax::Arg* keyword(const syntax::Stmt& s, std::string_view key) const;
  void push_context(support::Child frame);
  /// Re-enters `frames` (outermost first) as the diagnostics' context; pop each after.
  void push_frames(const ir::Frames& frames);
  void pop_context();
  bool count_generated(support::Span where);
  /// Charges `bytes` of model against opt_.memory_limit; false (reported at `where`, with the
  /// instance chain) once it is exceeded, which ends elaboration.
  bool charge(size_t bytes, support::Span where);
  /// The frames of the current context (innermost first), its links built on first use and
  /// charged then: a loop iteration that makes no entity allocates none.
  const ir::Frames& current_frames(support::Span where);
  /// The bytes an entity (node, element, surface) with a name of `name_length` characters
  /// really takes while the model is built (calibrated against peak RSS: docs/robustness.md).
  static size_t entity_bytes(size_t name_length);
  /// Whether entities made now are generated (inside a loop, an instance or a mirror) and so
  /// count towards the memory limit; written ones are bounded by the file size limit.
  bool generating() const { return !loop_names_.empty() || !instantiating_.empty(); }

  support::SourceManager& sm_;
  support::DiagnosticEngine& diags_;
  const CompileOptions& opt_;
  ir::Model& model_;
  Scopes scopes_;
  Evaluator eval_;
  std::unordered_map<std::string, support::Span> all_value_names_;  ///< for use-before-definition
  std::unordered_map<std::string, Defined> nodes_, elements_, surfaces_;
  std::unordered_set<std::string> broken_names_;  ///< see broken(); uses stay silent
  std::vector<Pending> pending_;
  std::unordered_map<std::string, const syntax::Stmt*> submodels_;
  std::vector<bool> override_used_;
  std::unordered_map<std::string, size_t> submodel_index_;  ///< into model_.submodels
  std::vector<std::string> instantiating_;  ///< submodels being instantiated, outermost first
  std::vector<MirrorRequest> mirrors_;
  std::unordered_map<std::string, support::Span> case_spans_;  ///< where each case is named
  std::vector<std::pair<int32_t, NameRef>> bone_cylinders_;    ///< surface, bone
  std::vector<bool> variant_used_;
  int32_t current_case_ = -1;
  std::optional<support::Span> case_mode_span_;  ///< the current case's `mode`, once set
  /// (case, element, what) -> where it was first set; what: 0 force, 1 length, 2 activation.
  std::map<std::tuple<int32_t, int32_t, int>, support::Span> muscle_settings_;
  std::vector<support::FileId> file_stack_;   ///< the importing chain, root first
  std::unordered_set<std::string> imported_;  ///< canonical paths already elaborated
  std::vector<std::unique_ptr<syntax::File>>
      files_;           ///< imported trees (submodels point into them)
  std::string prefix_;  ///< instance path of the submodel body being elaborated (`radial.`)
  std::vector<std::unordered_map<std::string, NameRef>> port_frames_;
  std::vector<support::Child> context_;  ///< outermost first
  /// chain_[i]: the frames of context_[0..i] once built (empty until an entity needs them).
  std::vector<ir::Frames> chain_;
  size_t generated_ = 0;  ///< statements executed, against opt_.expansion_limit
  size_t charged_ = 0;    ///< bytes of entities made, against opt_.memory_limit
  std::unordered_map<std::string, size_t> mirror_depth_;  ///< image -> mirrors of mirrors
  bool limit_hit_ = false;
  int suggestions_left_ = 0;
  /// Errors already counted when this file began (an earlier file of `check a b`): not ours.
  size_t errors_at_start_ = diags_.error_count();
  std::vector<std::string> loop_names_;  ///< enclosing loops, innermost last (for the limit error)
  std::vector<support::Span> loop_spans_;
};

}  // namespace sinew::frontend
