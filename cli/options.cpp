#include "cli/commands.hpp"

namespace sinew::cli {

void add_common_options(CLI::App& sub, CommonOptions& o) {
  sub.add_option("--color", o.color, "colour diagnostics: auto (a terminal), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  sub.add_option("--diagnostics-format", o.diagnostics_format,
                 "diagnostics on stderr as text, json or sarif")
      ->check(CLI::IsMember({"text", "json", "sarif"}));
  sub.add_option("--set", o.sets, "override a param: NAME=VALUE (with units, e.g. L=40mm)");
  sub.add_option("--variant", o.variants, "choose a variant: NAME=VALUE");
  sub.add_option("--threshold", o.threshold,
                 "relax: stop when every residual is below N newtons (0.25)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--under-relaxation", o.under_relaxation,
                 "relax: fraction of each displacement applied, in (0, 1] (0.5)")
      ->check(CLI::Range(1e-6, 1.0));
  sub.add_option("--max-iterations", o.max_iterations, "iteration cap (0: the solver's default)")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("-W", o.warning_flags,
                 "-Werror, -W<code|name>, -Wno-<code|name>, -Werror=<code|name>")
      ->allow_extra_args(false);
}

}  // namespace sinew::cli
