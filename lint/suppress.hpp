// In-source suppression comments: `% sinew: allow(W1003, orphan-node)` at the end of a line
// suppresses those codes on that line; on a line of its own, on the next line as well;
// `% sinew: allow-file(W1014)` anywhere suppresses them in the whole file. Codes are given by
// number or kebab name; an unknown one is itself a warning (W1017) with a did-you-mean.
#pragma once
#include <map>
#include <set>
#include <vector>

#include "support/diagnostics.hpp"

namespace sinew::lint {

class Suppressions {
 public:
  /// Scans `files` (those the model came from) for suppression comments, reporting unknown
  /// codes.
  void scan(const std::vector<support::FileId>& files, const support::SourceManager& sm,
            support::DiagnosticEngine& diags);
  /// True if `code` is allowed at the start of `span`.
  bool allows(support::Code code, const support::Span& span,
              const support::SourceManager& sm) const;

 private:
  void scan_file(support::FileId file, const support::SourceManager& sm,
                 support::DiagnosticEngine& diags);
  // (file, 1-based line) -> codes allowed on that line; file id -> codes allowed everywhere.
  std::map<std::pair<int32_t, uint32_t>, std::set<support::Code>> by_line_;
  std::map<int32_t, std::set<support::Code>> by_file_;
};

}  // namespace sinew::lint
