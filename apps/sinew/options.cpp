#include <cmath>
#include <string>

#include "apps/sinew/commands.hpp"

namespace sinew::cli {
namespace {

/// A finite number in [lo, hi] (or (lo, hi] when `lo_open`). CLI11's own PositiveNumber and
/// Range let `nan` through, because every comparison with NaN is false; a NaN threshold then
/// stops nothing and a NaN step moves every node to NaN.
CLI::Validator finite_number(double lo, double hi, bool lo_open, const std::string& what,
                             const std::string& name) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v)) return "`" + text + "` is not a number";
        if (!std::isfinite(v)) return "`" + text + "` is not a finite number; " + what;
        if (v < lo || (lo_open && v == lo) || v > hi)
          return "`" + text + "` is out of range; " + what;
        return {};
      },
      name);
}

}  // namespace

void add_common_options(CLI::App& sub, CommonOptions& o) {
  sub.add_option("--color", o.color, "colour diagnostics: auto (a terminal), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  sub.add_option("--diagnostics-format", o.diagnostics_format,
                 "diagnostics on stderr as text, json or sarif")
      ->check(CLI::IsMember({"text", "json", "sarif"}));
  sub.add_option("--error-limit", o.error_limit,
                 "errors shown per file in text diagnostics (50; 0 shows all; JSON and SARIF "
                 "always hold every one)")
      ->check(CLI::Range(size_t{0}, size_t{1} << 40));
  sub.add_option("--set", o.sets, "override a param: NAME=VALUE (with units, e.g. L=40mm)");
  sub.add_option("--variant", o.variants, "choose a variant: NAME=VALUE");
  sub.add_option("--threshold", o.threshold,
                 "relax: stop when every residual is below N newtons (0.25)")
      ->check(
          finite_number(0, HUGE_VAL, true, "expected a positive number of newtons", "POSITIVE"));
  sub.add_option("--tolerance", o.tolerance,
                 "newton: stop when the largest residual is below N newtons (1e-9)")
      ->check(
          finite_number(0, HUGE_VAL, true, "expected a positive number of newtons", "POSITIVE"));
  sub.add_option("--under-relaxation", o.under_relaxation,
                 "relax: fraction of each displacement applied, in (0, 1] (0.5)")
      ->check(finite_number(1e-6, 1.0, false, "expected a number in [1e-6, 1]", "[1e-6, 1]"));
  sub.add_option("--max-iterations", o.max_iterations, "iteration cap (0: the solver's default)")
      ->check(CLI::Range(0, 1 << 30));
  sub.add_option("--expansion-limit", o.expansion_limit,
                 "statements loops and instances may generate before E0320 (10000000)")
      ->check(CLI::Range(size_t{1}, size_t{1} << 40));
  sub.add_option("--memory-limit", o.memory_limit_mib,
                 "MiB of entities loops, instances and mirrors may generate before E0320 (512)")
      ->check(CLI::Range(size_t{1}, size_t{1} << 24));
  sub.add_option("-W", o.warning_flags,
                 "-Werror, -W<code|name>, -Wno-<code|name>, -Werror=<code|name>")
      ->allow_extra_args(false);
}

}  // namespace sinew::cli
