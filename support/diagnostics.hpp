// Diagnostics: the data model, the registry of codes and the engine that collects them.
// Rendering (text, JSON, SARIF) lives in render.hpp.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "support/source.hpp"

namespace sinew::support {

enum class Severity { note, help, warning, error };
std::string_view severity_name(Severity s);

/// Every diagnostic kind, generated from codes.def.
enum class Code {
#define SINEW_CODE(id, code, name, sev, summary) id,
#include "support/codes.def"
#undef SINEW_CODE
};

struct CodeInfo {
  Code id;
  std::string_view code;  ///< stable code, e.g. "E0201"
  std::string_view name;  ///< kebab-case name, e.g. "unknown-joint"
  Severity default_severity;
  std::string_view summary;  ///< one line, for `sinew explain` and SARIF rules
};
const CodeInfo& code_info(Code c);
const std::vector<CodeInfo>& all_codes();
/// Looks a code up by "E0201" or by "unknown-joint".
std::optional<Code> find_code(std::string_view code_or_name);

struct Label {
  Span span;
  std::string text;
  bool primary = false;
};

/// A note or help line attached to a diagnostic, optionally pointing somewhere.
struct Child {
  Severity level = Severity::note;
  std::string message;
  std::optional<Span> span;
};

/// A machine-applicable fix: replace the text of `span` by `replacement` (an editor's code
/// action, JSON's and SARIF's `fixes`). Its message is also a help line of the diagnostic.
struct Fix {
  std::string message;
  Span span;
  std::string replacement;
};

struct Diagnostic {
  Code code;
  Severity severity;
  std::string message;
  std::vector<Label> labels;  ///< labels[0] is the primary span when present
  std::vector<Child> children;
  bool suppressed = false;  ///< suppressed in source: kept for SARIF, not printed
  std::vector<Fix> fixes;   ///< machine-applicable edits (each also a help line)

  const Label* primary() const;
};

/// Builder returned by DiagnosticEngine::emit; the diagnostic is committed when it is
/// destroyed (or on `.commit()`).
class DiagnosticBuilder {
 public:
  DiagnosticBuilder(class DiagnosticEngine* engine, Diagnostic d)
      : engine_(engine), d_(std::move(d)) {}
  DiagnosticBuilder(DiagnosticBuilder&& o) noexcept : engine_(o.engine_), d_(std::move(o.d_)) {
    o.engine_ = nullptr;
  }
  DiagnosticBuilder(const DiagnosticBuilder&) = delete;
  DiagnosticBuilder& operator=(const DiagnosticBuilder&) = delete;
  DiagnosticBuilder& operator=(DiagnosticBuilder&&) = delete;
  ~DiagnosticBuilder() { commit(); }

  DiagnosticBuilder& label(Span span, std::string text);
  DiagnosticBuilder& note(std::string message, std::optional<Span> span = std::nullopt);
  DiagnosticBuilder& help(std::string message, std::optional<Span> span = std::nullopt);
  /// A help line `message` and the fix it describes: `span`'s text becomes `replacement`.
  DiagnosticBuilder& fix(Span span, std::string replacement, std::string message);
  /// As fix(), when the text of `span` is `written` (a name reached through a loop index is
  /// not what its statement spells); else only the help line.
  DiagnosticBuilder& fix_if(Span span, std::string_view written, std::string replacement,
                            std::string message);
  /// Marks the diagnostic suppressed (e.g. by a `% sinew: allow(CODE)` comment): it is kept
  /// for SARIF and JSON but not printed as text nor counted.
  DiagnosticBuilder& suppress(bool on = true) {
    d_.suppressed = on;
    return *this;
  }
  void commit();
  void cancel() { engine_ = nullptr; }

 private:
  class DiagnosticEngine* engine_;
  Diagnostic d_;
};

/// Per-code severity control (-W, -Wno-, -Werror=) applied as diagnostics are emitted.
struct SeverityPolicy {
  std::vector<std::pair<Code, std::optional<Severity>>> overrides;  ///< nullopt = disabled
  bool warnings_as_errors = false;
};

/// Collects diagnostics. An instantiation-context stack (RAII ContextScope) adds
/// "in instance …" notes to everything emitted inside it. A diagnostic equal to an earlier one
/// in code, severity, message and labels (the same statement reached again through a loop or
/// another instance) is folded into it: counted once, with a note naming the repeats.
class DiagnosticEngine {
 public:
  explicit DiagnosticEngine(const SourceManager& sources) : sources_(&sources) {}

  DiagnosticBuilder emit(Code code, Span primary, std::string message, std::string label = {});
  /// A diagnostic with no source location (e.g. a missing file).
  DiagnosticBuilder emit_global(Code code, std::string message);

  void set_policy(SeverityPolicy policy) { policy_ = std::move(policy); }
  void set_error_limit(size_t n) { error_limit_ = n; }

  void push_context(Child frame) { context_.push_back(std::move(frame)); }
  void pop_context() { context_.pop_back(); }

  /// Diagnostics in source order (file, offset), stable.
  std::vector<Diagnostic> sorted() const;
  const std::vector<Diagnostic>& diagnostics() const { return diags_; }
  size_t error_count() const { return errors_; }
  size_t warning_count() const { return warnings_; }
  bool has_errors() const { return errors_ > 0; }
  bool error_limit_reached() const { return error_limit_ && errors_ >= error_limit_; }
  const SourceManager& sources() const { return *sources_; }
  void clear();

 private:
  friend class DiagnosticBuilder;
  void add(Diagnostic d);
  /// The same diagnostic again (a loop body or submodel reached many times): counted on the
  /// first one, whose last note says how often and where, instead of being repeated.
  struct Fold {
    size_t index = 0;  ///< into diags_
    size_t repeats = 0;
    std::vector<std::string> where;  ///< the first few repeats' distinguishing notes
    size_t note = SIZE_MAX;          ///< the fold note among the first one's children
  };
  bool fold(Diagnostic& d);

  const SourceManager* sources_;
  std::vector<Diagnostic> diags_;
  std::unordered_map<std::string, Fold> folds_;  ///< fold_key -> the first of its kind
  std::vector<Child> context_;
  SeverityPolicy policy_;
  size_t errors_ = 0, warnings_ = 0, error_limit_ = 0;
};

class ContextScope {
 public:
  ContextScope(DiagnosticEngine& e, Child frame) : e_(e) { e_.push_context(std::move(frame)); }
  ~ContextScope() { e_.pop_context(); }
  ContextScope(const ContextScope&) = delete;
  ContextScope& operator=(const ContextScope&) = delete;

 private:
  DiagnosticEngine& e_;
};

/// Closest candidate by edit distance, for "did you mean" (nullopt if none is close).
std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string>& candidates);
size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace sinew::support
