#include "batch/batch_params.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace sinew::cli::batch {
namespace {

using support::Code;

constexpr size_t kMaxRangeValues = 1'000'000;

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool is_identifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

bool is_unit(std::string_view s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '/' || c == '^' || c == '*'))
      return false;
  return true;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  for (size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == sep) {
      parts.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  return parts;
}

// Reports E0020 at `part` of `text` (a sub-view of it), or at the whole span.
struct Reporter {
  std::string_view text;
  support::Span span;
  support::DiagnosticEngine& diags;

  support::Span at(std::string_view part) const {
    support::Span s = span;
    if (part.data() >= text.data() && part.data() + part.size() <= text.data() + text.size()) {
      s.begin = span.begin + static_cast<uint32_t>(part.data() - text.data());
      s.end = s.begin + static_cast<uint32_t>(std::max<size_t>(part.size(), 1));
    }
    return s;
  }
  void error(std::string_view part, std::string message, std::string label, std::string help) {
    auto d = diags.emit(Code::bad_batch_param, at(part), std::move(message), std::move(label));
    if (!help.empty()) d.help(std::move(help));
  }
};

const char* kForms =
    "write a list `n=1,2,3`, a range `L=10mm:20mm:5` or a distribution `x=uniform(1,2)`";

// Parses `items`, each a quantity in the same unit as `unit` (set by the first one).
std::optional<std::vector<double>> quantities(const std::vector<std::string_view>& items,
                                              std::string& unit, Reporter& r) {
  std::vector<double> out;
  for (size_t i = 0; i < items.size(); ++i) {
    std::string_view item = trim(items[i]);
    auto q = parse_quantity(item);
    if (!q) {
      r.error(item.empty() ? items[i] : item, fmt::format("`{}` is not a number with a unit", item),
              "expected e.g. `12.5mm`", kForms);
      return std::nullopt;
    }
    if (i == 0) unit = q->unit;
    if (q->unit != unit) {
      r.error(item,
              fmt::format("`{}` is in `{}` but the first value is in `{}`", item,
                          q->unit.empty() ? "no unit" : q->unit, unit.empty() ? "no unit" : unit),
              "another unit", "write every value of one parameter in the same unit");
      return std::nullopt;
    }
    out.push_back(q->value);
  }
  return out;
}

std::optional<ParamAxis> parse_range(std::string_view values, ParamAxis axis, Reporter& r) {
  auto parts = split(values, ':');
  if (parts.size() != 3) {
    r.error(values, "a range is `FROM:TO:COUNT`", "not three `:`-separated parts", kForms);
    return std::nullopt;
  }
  auto ends = quantities({parts[0], parts[1]}, axis.unit, r);
  if (!ends) return std::nullopt;
  std::string_view count_text = trim(parts[2]);
  size_t count = 0;
  auto [end, ec] = std::from_chars(count_text.data(), count_text.data() + count_text.size(), count);
  if (ec != std::errc() || end != count_text.data() + count_text.size() || count == 0 ||
      count > kMaxRangeValues) {
    r.error(
        parts[2],
        fmt::format("the count of a range must be a whole number from 1 to {}", kMaxRangeValues),
        "not a count", "`L=10mm:20mm:5` gives 10, 12.5, 15, 17.5 and 20 mm");
    return std::nullopt;
  }
  double from = (*ends)[0], to = (*ends)[1];
  for (size_t i = 0; i < count; ++i) {
    double t = count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1);
    axis.values.push_back(i + 1 == count && count > 1 ? to : from + (to - from) * t);
  }
  return axis;
}

std::optional<ParamAxis> parse_distribution(std::string_view values, ParamAxis axis, Reporter& r) {
  size_t open = values.find('(');
  std::string_view name = trim(values.substr(0, open));
  if (name != "uniform" && name != "normal") {
    r.error(name, fmt::format("unknown distribution `{}`", name), "not a distribution",
            "the distributions are `uniform(LOW, HIGH)` and `normal(MEAN, SD)`");
    return std::nullopt;
  }
  if (values.back() != ')') {
    r.error(values.substr(values.size() - 1), "missing `)`", "expected `)` here", "");
    return std::nullopt;
  }
  auto args = split(values.substr(open + 1, values.size() - open - 2), ',');
  if (args.size() != 2) {
    r.error(values, fmt::format("`{}` takes two values", name), "not two values", "");
    return std::nullopt;
  }
  auto two = quantities({args[0], args[1]}, axis.unit, r);
  if (!two) return std::nullopt;
  axis.a = (*two)[0];
  axis.b = (*two)[1];
  axis.dist = name == "uniform" ? Dist::uniform : Dist::normal;
  if (axis.dist == Dist::uniform && !(axis.a < axis.b)) {
    r.error(values, "uniform(LOW, HIGH) needs LOW < HIGH", "empty interval", "");
    return std::nullopt;
  }
  if (axis.dist == Dist::normal && !(axis.b > 0)) {
    r.error(args[1], "normal(MEAN, SD) needs SD > 0", "not positive", "");
    return std::nullopt;
  }
  return axis;
}

}  // namespace

std::optional<Quantity> parse_quantity(std::string_view text) {
  text = trim(text);
  if (text.empty()) return std::nullopt;
  std::string s(text);
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || !std::isfinite(v)) return std::nullopt;
  // strtod also reads `inf`, `nan` and hex floats; accept plain decimal numbers only.
  if (s.find_first_of("xXnN") < static_cast<size_t>(end - s.c_str())) return std::nullopt;
  std::string_view unit = trim(std::string_view(s).substr(static_cast<size_t>(end - s.c_str())));
  if (!unit.empty() && !is_unit(unit)) return std::nullopt;
  return Quantity{v, std::string(unit)};
}

std::optional<ParamAxis> parse_param(std::string_view text, support::Span span,
                                     support::DiagnosticEngine& diags) {
  Reporter r{text, span, diags};
  size_t eq = text.find('=');
  std::string_view name = trim(text.substr(0, eq == std::string_view::npos ? 0 : eq));
  if (eq == std::string_view::npos || !is_identifier(name)) {
    r.error(eq == std::string_view::npos ? text : text.substr(0, eq),
            fmt::format("`--param` expects NAME=VALUES, got `{}`", text),
            eq == std::string_view::npos ? "no `=`" : "not a name", kForms);
    return std::nullopt;
  }
  std::string_view values = trim(text.substr(eq + 1));
  ParamAxis axis;
  axis.name = std::string(name);
  if (values.empty()) {
    r.error(text.substr(eq), fmt::format("no values for `{}`", name), "nothing after `=`", kForms);
    return std::nullopt;
  }
  if (values.find('(') != std::string_view::npos) return parse_distribution(values, axis, r);
  if (values.find(':') != std::string_view::npos) return parse_range(values, axis, r);
  auto list = quantities(split(values, ','), axis.unit, r);
  if (!list) return std::nullopt;
  axis.values = std::move(*list);
  return axis;
}

std::optional<Shard> parse_shard(std::string_view text, support::Span span,
                                 support::DiagnosticEngine& diags) {
  size_t slash = text.find('/');
  Shard s;
  auto number = [](std::string_view t, size_t& out) {
    t = trim(t);
    auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
    return ec == std::errc() && end == t.data() + t.size() && !t.empty();
  };
  if (slash != std::string_view::npos && number(text.substr(0, slash), s.index) &&
      number(text.substr(slash + 1), s.count) && s.count > 0 && s.index < s.count)
    return s;
  diags
      .emit(Code::bad_shard, span, fmt::format("`--shard {}` is not K/N with 0 <= K < N", text),
            "not a shard")
      .help("shards are numbered from 0, like a Slurm array: `--shard $SLURM_ARRAY_TASK_ID/4`");
  return std::nullopt;
}

}  // namespace sinew::cli::batch
