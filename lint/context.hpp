// Shared state of one lint run: the model, derived facts that several rules need (which nodes
// are held, which elements touch each node) and the one way rules report a finding.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "lint/suppress.hpp"
#include "ir/model.hpp"
#include "support/diagnostics.hpp"

namespace sinew::lint {

/// A finding of a rule, before it becomes a diagnostic. `where` gives the primary span and the
/// instantiation frames (notes, innermost first) through the model's provenance.
struct Finding {
  support::Code code;
  ir::ProvId where;
  std::string message{};
  std::string label{};
  std::vector<std::pair<ir::ProvId, std::string>> related{};  ///< secondary labels
  std::vector<std::string> notes{};
  std::string help{};
};

class Context {
 public:
  /// `library_dirs`: see lint::Options.
  Context(const ir::Model& model, support::DiagnosticEngine& diags,
          const std::vector<std::string>& library_dirs = {});

  const ir::Model& model() const { return model_; }
  /// Grounded nodes; in a model whose every case is in `forces` mode, also every node a bone
  /// touches (that mode holds them).
  bool held(ir::NodeId n) const { return held_[n.index()]; }
  /// Elements whose path contains the node (each once).
  const std::vector<ir::ElementId>& elements_at(ir::NodeId n) const { return incident_[n.index()]; }
  /// True if some case puts a non-zero point load on the node.
  bool point_loaded(ir::NodeId n) const { return loaded_[n.index()]; }

  void report(const Finding& f);

 private:
  /// Is `file` under a library folder? (Even as the root file: the stdlib is not the user's.)
  bool in_library(support::FileId file);
  /// Where a finding at `prov` shows in the user's files: its own span, else the innermost
  /// instantiation in a user file; invalid when there is none.
  support::Span user_span(const ir::Provenance& prov);

  const ir::Model& model_;
  support::DiagnosticEngine& diags_;
  Suppressions suppressions_;
  std::vector<bool> held_, loaded_;
  std::vector<std::vector<ir::ElementId>> incident_;
  std::vector<std::string> library_dirs_;  ///< canonical
  std::map<int32_t, bool> in_library_;     ///< by FileId value, computed once
};

/// The element's axial stiffness EA in N: the law's when set, else modulus (N/mm^2) x pi r^2.
double axial_stiffness(const ir::Element& e);
/// Distance in mm between two points.
double distance(const ir::Vec3& a, const ir::Vec3& b);
/// "`name`" or "#index" when the entity has no name.
std::string quoted(const std::string& name, size_t index);

}  // namespace sinew::lint
