#include "engine/sensitivity_params.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "engine/session.hpp"
#include "frontend/units.hpp"
#include "ir/verify.hpp"
#include "runtime/kept.hpp"

namespace sinew::engine {
namespace {

/// The param's value `internal` as text in the unit it was written in, to 17 digits.
std::string value_text(double internal, const std::string& unit, double to_internal) {
  const double v = internal / to_internal;
  return unit.empty() ? fmt::format("{:.17g}", v) : fmt::format("{:.17g} {}", v, unit);
}

/// 1e-5 of the value, at least 1e-5 mm or N and 1e-6 of anything else (a fraction along a
/// bone, an angle in rad): small against the model's lengths, large against rounding.
double param_step(double value, const std::string& internal_unit) {
  const double floor = internal_unit == "mm" || internal_unit == "N" ? 1.0 : 0.1;
  return 1e-5 * std::max(std::abs(value), floor);
}

}  // namespace

Recompile file_recompiler(const std::string& path, const frontend::CompileOptions& options,
                          Session& session) {
  return [path, options, &session](const std::string& name, const std::string& text,
                                   std::string& why) -> std::optional<ir::Model> {
    frontend::CompileOptions again = options;
    std::erase_if(again.sets, [&](const frontend::Override& o) { return o.name == name; });
    support::Span span = session.add_command_line(fmt::format("--set {}={}", name, text));
    span.begin = 6;
    again.sets.push_back({name, text, span});
    support::DiagnosticEngine diags(session.sources());
    auto model = frontend::compile_file(path, session.sources(), diags, again);
    if (!model || diags.error_count() > 0 || !ir::verify(*model, diags)) {
      why = fmt::format("the model does not compile with {}={}", name, text);
      return std::nullopt;
    }
    return model;
  };
}

std::vector<runtime::SensitivityParameter> param_parameters(const ir::Model& model,
                                                            std::optional<ir::CaseId> which,
                                                            Recompile recompile) {
  std::vector<runtime::SensitivityParameter> out;
  auto shared = std::make_shared<Recompile>(std::move(recompile));
  for (const ir::Param& p : model.params) {
    if (!p.used) continue;
    const auto info = frontend::find_unit(p.unit);
    const double to_internal = info ? info->to_internal : 1.0;
    const std::string unit = info ? frontend::internal_unit(info->dim) : std::string();
    const std::string written = info ? p.unit : std::string();
    const double value = p.value;
    out.push_back({p.name, unit, value, param_step(value, unit), false,
                   [shared, name = p.name, written, to_internal, value, which](double delta,
                                                                               runtime::Model& pm) {
                     std::string why;
                     auto ir =
                         (*shared)(name, value_text(value + delta, written, to_internal), why);
                     if (!ir) return why;
                     pm = runtime::lower(*ir, which);
                     return std::string();
                   }});
  }
  return out;
}

runtime::SensitivityReport case_sensitivities(const ir::Model& model,
                                              std::optional<ir::CaseId> which,
                                              const runtime::CaseResult& result,
                                              const Recompile& recompile) {
  const runtime::Model packed = runtime::lower(model, which);
  auto params = runtime::input_parameters(model, packed);
  if (recompile && runtime::sensitivity_precondition(result).empty())
    for (auto& p : param_parameters(model, which, recompile)) params.push_back(std::move(p));
  return runtime::sensitivities(model, packed, result, params);
}

}  // namespace sinew::engine
