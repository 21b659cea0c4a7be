#include "report/sensitivity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "report/table.hpp"

namespace sinew::cli {
namespace {

void optional_field(support::JsonWriter& w, const char* key, const std::optional<double>& v) {
  w.key(key);
  if (v)
    w.value(*v);
  else
    w.null();
}

/// The ranking key: |elasticity| where there is one, else |dy/dp p| (output units).
double rank(const runtime::Sensitivity& s) {
  if (s.elasticity) return std::abs(*s.elasticity);
  return s.derivative ? std::abs(*s.derivative * s.parameter_value) : -1;
}

/// `+ 0.0` turns -0 (an exact zero derivative times a negative value) into 0: a table that
/// prints `-0` reads as a sign the model does not have.
std::string number(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? fmt::format("{:.4g}", *v + 0.0) : std::string("-");
}

}  // namespace

void json_sensitivities(support::JsonWriter& w, const runtime::SensitivityReport& s) {
  if (!s.note.empty()) w.field("sensitivities_note", s.note);
  w.key("sensitivities").begin_array();
  for (const auto& r : s.rows) {
    w.begin_object()
        .field("output", r.output)
        .field("parameter", r.parameter)
        .field("unit", r.unit)
        .field("parameter_value", r.parameter_value);
    optional_field(w, "derivative", r.derivative);
    optional_field(w, "elasticity", r.elasticity);
    if (!r.reason.empty()) w.field("reason", r.reason);
    w.end_object();
  }
  w.end_array();
}

std::string sensitivity_table(const runtime::SensitivityReport& s) {
  std::string out = "\nsensitivities (the parameters that move each output most)\n";
  if (!s.note.empty()) return out + "  none: " + s.note + "\n";
  std::vector<std::string> order;
  std::map<std::string, std::vector<const runtime::Sensitivity*>> by_output;
  for (const auto& r : s.rows) {
    auto& list = by_output[r.output];
    if (list.empty()) order.push_back(r.output);
    list.push_back(&r);
  }
  Table t({"output", "value", "parameter", "derivative", "unit", "elasticity"},
          {false, true, false, true, false, true});
  for (const auto& name : order) {
    auto list = by_output[name];
    std::stable_sort(list.begin(), list.end(),
                     [](const auto* a, const auto* b) { return rank(*a) > rank(*b); });
    for (size_t k = 0; k < list.size() && k < kRankedPerOutput; ++k) {
      const runtime::Sensitivity& r = *list[k];
      t.add({k ? "" : name, k ? "" : number(r.output_value), r.parameter,
             r.derivative ? number(r.derivative) : "- (" + r.reason + ")", r.unit,
             number(r.elasticity)});
    }
  }
  return out + t.str();
}

}  // namespace sinew::cli
