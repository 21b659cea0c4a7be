#include "ir/lint/lint.hpp"

namespace sinew::lint {

void run(const ir::Model& model, support::DiagnosticEngine& diags) {
  // Rules are added one file each under ir/lint/ (see issue 6).
  (void)model;
  (void)diags;
}

}  // namespace sinew::lint
