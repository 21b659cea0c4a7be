#include "batch/batch_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "engine/session.hpp"
#include "report/engine_names.hpp"

namespace sinew::cli::batch {
namespace {

using Json = nlohmann::ordered_json;

// splitmix64's finaliser: a good 64-bit mix, so nearby counters give unrelated numbers.
uint64_t mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A uniform number in [0, 1) from (seed, axis, sample, k): 53 random bits.
double unit_uniform(uint64_t seed, size_t axis, size_t sample, uint64_t k) {
  uint64_t h =
      mix(mix(mix(seed) ^ static_cast<uint64_t>(axis)) ^ (static_cast<uint64_t>(sample) * 2 + k));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

size_t grid_points(const Plan& plan) {
  size_t n = 1;
  for (const auto& p : plan.params)
    if (!p.sampled()) n *= p.values.size();
  return n;
}

bool any_sampled(const Plan& plan) {
  for (const auto& p : plan.params)
    if (p.sampled()) return true;
  return false;
}

size_t combos(const FilePlan& f) {
  size_t n = 1;
  for (const auto& v : f.variants) n *= v.choices.size();
  return n;
}

const char* dist_name(Dist d) {
  return d == Dist::uniform ? "uniform" : d == Dist::normal ? "normal" : "list";
}

// Fills key.params for parameter point `point` (grid index major, sample index minor).
void decode_point(const Plan& plan, size_t point, RunKey& key) {
  size_t samples = any_sampled(plan) ? std::max<size_t>(plan.samples, 1) : 1;
  size_t sample = point % samples;
  size_t grid = point / samples;
  key.params.assign(plan.params.size(), 0.0);
  for (size_t i = plan.params.size(); i-- > 0;) {
    const auto& p = plan.params[i];
    if (p.sampled()) {
      key.params[i] = sample_value(plan, i, sample);
    } else {
      key.params[i] = p.values[grid % p.values.size()];
      grid /= p.values.size();
    }
  }
}

}  // namespace

size_t Plan::param_points() const {
  return grid_points(*this) * (any_sampled(*this) ? samples : 1);
}

size_t Plan::runs_of(size_t file) const { return combos(files.at(file)) * param_points(); }

size_t Plan::total() const {
  size_t n = 0;
  for (size_t f = 0; f < files.size(); ++f) n += runs_of(f);
  return n;
}

std::vector<std::string> Plan::variant_columns() const {
  std::vector<std::string> names;
  for (const auto& f : files)
    for (const auto& v : f.variants)
      if (std::find(names.begin(), names.end(), v.name) == names.end()) names.push_back(v.name);
  return names;
}

RunKey run_key(const Plan& plan, size_t run) {
  RunKey key;
  key.run = run;
  size_t rest = run;
  while (key.file + 1 < plan.files.size() && rest >= plan.runs_of(key.file)) {
    rest -= plan.runs_of(key.file);
    ++key.file;
  }
  const FilePlan& f = plan.files.at(key.file);
  size_t points = plan.param_points();
  decode_point(plan, rest % points, key);
  size_t combo = rest / points;
  key.variants.resize(f.variants.size());
  for (size_t i = f.variants.size(); i-- > 0;) {
    const auto& v = f.variants[i];
    key.variants[i] = {v.name, v.choices[combo % v.choices.size()]};
    combo /= v.choices.size();
  }
  return key;
}

std::string describe(const Plan& plan, const RunKey& key) {
  std::string out = fmt::format("run {} (file={}", key.run, plan.files.at(key.file).path);
  for (const auto& [name, choice] : key.variants) out += fmt::format(", {}={}", name, choice);
  for (size_t i = 0; i < key.params.size(); ++i)
    out += fmt::format(", {}={}", plan.params[i].column(), key.params[i]);
  return out + ")";
}

std::string override_text(double value, const std::string& unit) {
  return unit.empty() ? fmt::format("{}", value) : fmt::format("{} {}", value, unit);
}

double sample_value(const Plan& plan, size_t axis, size_t sample) {
  const ParamAxis& p = plan.params.at(axis);
  double u = unit_uniform(plan.seed, axis, sample, 0);
  if (p.dist == Dist::uniform) return p.a + (p.b - p.a) * u;
  // Box-Muller; 1 - u lies in (0, 1], so the log is finite.
  double v = unit_uniform(plan.seed, axis, sample, 1);
  return p.a + p.b * std::sqrt(-2.0 * std::log(1.0 - u)) * std::cos(2.0 * std::numbers::pi * v);
}

std::string plan_json(const Plan& plan) {
  Json j;
  j["files"] = Json::array();
  for (const auto& f : plan.files) {
    Json jf{{"path", f.path}, {"digest", f.digest}, {"variants", Json::array()}};
    for (const auto& v : f.variants)
      jf["variants"].push_back({{"name", v.name}, {"choices", v.choices}});
    j["files"].push_back(jf);
  }
  j["params"] = Json::array();
  for (const auto& p : plan.params) {
    Json jp{{"name", p.name}, {"unit", p.unit}, {"kind", dist_name(p.dist)}};
    if (p.sampled()) {
      jp["a"] = p.a;
      jp["b"] = p.b;
    } else {
      jp["values"] = p.values;
    }
    j["params"].push_back(jp);
  }
  j["samples"] = plan.samples;
  j["seed"] = plan.seed;
  j["cases"] = plan.cases;
  j["sets"] = plan.sets;
  j["solver"] = {{"name", plan.solver},
                 {"threshold_N", plan.threshold},
                 {"under_relaxation", plan.under_relaxation},
                 {"tolerance_N", plan.tolerance},
                 {"max_iterations", plan.max_iterations}};
  if (!plan.table.empty()) j["table"] = plan.table;  // absent: the tension table, as before
  // Written only when not the defaults: the headers (and hashes) of other plans stay as before.
  if (plan.expansion_limit != Plan{}.expansion_limit) j["expansion_limit"] = plan.expansion_limit;
  if (plan.memory_limit_mib != Plan{}.memory_limit_mib)
    j["memory_limit_MiB"] = plan.memory_limit_mib;
  return j.dump();
}

std::optional<Plan> plan_from_json(const std::string& text) {
  try {
    Json j = Json::parse(text);
    Plan plan;
    for (const auto& jf : j.at("files")) {
      FilePlan f{jf.at("path").get<std::string>(), {}, jf.value("digest", std::string())};
      for (const auto& jv : jf.at("variants"))
        f.variants.push_back(
            {jv.at("name").get<std::string>(), jv.at("choices").get<std::vector<std::string>>()});
      plan.files.push_back(std::move(f));
    }
    for (const auto& jp : j.at("params")) {
      ParamAxis p{jp.at("name").get<std::string>(), jp.at("unit").get<std::string>(), {}, {}, 0, 0};
      std::string kind = jp.at("kind").get<std::string>();
      p.dist = kind == "uniform" ? Dist::uniform : kind == "normal" ? Dist::normal : Dist::none;
      if (p.sampled()) {
        p.a = jp.at("a").get<double>();
        p.b = jp.at("b").get<double>();
      } else {
        p.values = jp.at("values").get<std::vector<double>>();
      }
      plan.params.push_back(std::move(p));
    }
    plan.samples = j.at("samples").get<size_t>();
    plan.seed = j.at("seed").get<uint64_t>();
    plan.cases = j.at("cases").get<std::vector<std::string>>();
    plan.sets = j.at("sets").get<std::vector<std::string>>();
    const auto& s = j.at("solver");
    plan.solver = s.at("name").get<std::string>();
    plan.threshold = s.at("threshold_N").get<double>();
    plan.under_relaxation = s.at("under_relaxation").get<double>();
    plan.tolerance = s.value("tolerance_N", 1e-9);  // tables written before --tolerance
    plan.max_iterations = s.at("max_iterations").get<int>();
    plan.table = j.value("table", std::string());
    plan.expansion_limit = j.value("expansion_limit", Plan{}.expansion_limit);
    plan.memory_limit_mib = j.value("memory_limit_MiB", Plan{}.memory_limit_mib);
    return plan;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

std::string plan_hash(const Plan& plan) {
  // Over the canonical JSON (with each file's content digest) and the version.
  return fmt::format("{:016x}", fnv1a(plan_json(plan) + "|sinew " + std::string(version())));
}

std::string plan_difference(const Plan& old, const Plan& now) {
  if (old.files.size() == now.files.size())
    for (size_t i = 0; i < old.files.size(); ++i)
      if (old.files[i].path == now.files[i].path && old.files[i].digest != now.files[i].digest)
        return fmt::format(
            "`{}` (or a file it imports) was edited since the table was written, so its runs "
            "would mix results of two models",
            now.files[i].path);
  if (plan_json(old) == plan_json(now)) return "it was written by another version of sinew";
  return "it was written by a different batch plan";
}

uint64_t fnv1a(std::string_view text, uint64_t h) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace sinew::cli::batch
