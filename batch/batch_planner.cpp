#include "batch/batch_planner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "batch/batch_params.hpp"
#include "engine/pipeline.hpp"
#include "report/engine_names.hpp"

namespace sinew::cli::batch {
namespace {

using support::Code;

// A --variant selection: every variant of every file, or one variant's choices (or all).
struct Selection {
  bool every_variant = false;
  std::map<std::string, std::pair<std::vector<std::string>, support::Span>>
      named;  // empty list: all
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == ',') {
      out.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  return out;
}

std::optional<Selection> parse_selections(const Request& req, Session& s) {
  Selection sel;
  bool ok = true;
  for (const auto& t : req.variants) {
    if (t.value == "all") {
      sel.every_variant = true;
      continue;
    }
    size_t eq = t.value.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == t.value.size()) {
      s.diags()
          .emit(Code::bad_option_value, t.span,
                fmt::format("`--variant` expects `all`, NAME=all or NAME=A,B; got `{}`", t.value),
                "not a variant selection")
          .help("e.g. `--variant topology=all` or `--variant topology=rhombus,v_cable`");
      ok = false;
      continue;
    }
    std::string choices = t.value.substr(eq + 1);
    auto list = choices == "all" ? std::vector<std::string>{} : split_list(choices);
    sel.named[t.value.substr(0, eq)] = {list, t.span};
  }
  if (!ok) return std::nullopt;
  return sel;
}

std::optional<std::vector<ParamAxis>> parse_axes(const Request& req, Session& s) {
  std::vector<ParamAxis> axes;
  bool ok = true;
  for (const auto& t : req.params) {
    auto axis = parse_param(t.value, t.span, s.diags());
    if (!axis) {
      ok = false;
      continue;
    }
    auto same = [&](const ParamAxis& a) { return a.name == axis->name; };
    if (std::any_of(axes.begin(), axes.end(), same)) {
      s.diags().emit(Code::bad_batch_param, t.span, fmt::format("`{}` is given twice", axis->name),
                     "again here");
      ok = false;
      continue;
    }
    axes.push_back(std::move(*axis));
  }
  if (!ok) return std::nullopt;
  return axes;
}

bool check_sampling(const Request& req, const std::vector<ParamAxis>& axes, Session& s) {
  bool sampled = std::any_of(axes.begin(), axes.end(), [](const auto& a) { return a.sampled(); });
  if (sampled && req.samples == 0) {
    s.diags()
        .emit_global(Code::bad_batch_param, "a distribution param needs `--sample N`")
        .help("e.g. `--sample 100 --seed 7 --param x=uniform(1,2)`");
    return false;
  }
  if (!sampled && req.samples > 0) {
    s.diags()
        .emit_global(Code::bad_batch_param, "`--sample` is given but no param is a distribution")
        .help("give one, e.g. `--param x=uniform(1,2)`, or drop `--sample`");
    return false;
  }
  return true;
}

std::vector<std::string> names_of(const auto& items) {
  std::vector<std::string> names;
  for (const auto& i : items) names.push_back(i.name);
  return names;
}

void unknown(Session& s, support::Span span, const std::string& file, const std::string& name,
             std::string_view what, const std::vector<std::string>& names) {
  auto d = s.diags().emit(Code::bad_option_value, span,
                          fmt::format("`{}` has no {} `{}`", file, what, name),
                          fmt::format("no such {}", what));
  if (auto guess = support::closest_name(name, names))
    d.help(fmt::format("did you mean `{}`?", *guess));
  else if (names.empty())
    d.note(fmt::format("it has no {}s", what));
  else
    d.note(fmt::format("its {}s are: {}", what, fmt::join(names, ", ")));
}

// The variant axes of one compiled file, checking the named choices.
std::vector<VariantAxis> file_variants(const ir::Model& m, const std::string& file,
                                       const Selection& sel, std::map<std::string, bool>& seen,
                                       Session& s, bool& ok) {
  std::vector<VariantAxis> axes;
  for (const auto& v : m.variants) {
    auto it = sel.named.find(v.name);
    if (it == sel.named.end() && !sel.every_variant) continue;
    VariantAxis axis{v.name, v.choices};
    if (it != sel.named.end()) {
      seen[v.name] = true;
      if (!it->second.first.empty()) axis.choices = it->second.first;
      for (const auto& c : axis.choices)
        if (std::find(v.choices.begin(), v.choices.end(), c) == v.choices.end()) {
          unknown(s, it->second.second, file, c, "choice of `" + v.name + "`", v.choices);
          ok = false;
        }
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

// Names that a file must know: every --param and every --case.
void check_names(const ir::Model& m, const std::string& file, const Request& req,
                 const std::vector<ParamAxis>& axes, Session& s, bool& ok) {
  auto params = names_of(m.params);
  for (size_t i = 0; i < axes.size(); ++i)
    if (std::find(params.begin(), params.end(), axes[i].name) == params.end()) {
      support::Span name = req.params[i].span;  // the caret goes under the name only
      name.end =
          std::min(name.end, name.begin + static_cast<uint32_t>(req.params[i].value.find('=')));
      unknown(s, name, file, axes[i].name, "param", params);
      ok = false;
    }
  auto cases = names_of(m.cases);
  if (cases.empty()) cases.emplace_back("default");
  for (const auto& c : req.cases)
    if (std::find(cases.begin(), cases.end(), c.value) == cases.end()) {
      unknown(s, c.span, file, c.value, "case", cases);
      ok = false;
    }
}

// The digest of every file that `probe` loaded, in load order (which the text determines):
// the model and its imports. Command-line buffers are left out (the plan holds them), and so
// are paths, so that machines with the stdlib elsewhere agree.
std::string sources_digest(Session& probe) {
  uint64_t h = fnv1a("sinew sources");
  bool any = false;
  for (size_t i = 0; i < probe.sources().size(); ++i) {
    const auto& f = probe.sources().file(support::FileId{static_cast<int32_t>(i)});
    if (f.path() == "<command line>") continue;
    h = fnv1a(fmt::format("|{}|", f.text().size()), h);
    h = fnv1a(f.text(), h);
    any = true;
  }
  return any ? fmt::format("{:016x}", h) : std::string();
}

// Compiles `file` with the fixed --set values only; nullopt if it does not compile (its runs
// will then fail one by one and say why). `digest` receives sources_digest() either way.
std::optional<ir::Model> discover(const std::string& file, const Request& req,
                                  std::string& digest) {
  Session probe;
  CommonOptions common;
  common.expansion_limit = req.expansion_limit;
  common.memory_limit_mib = req.memory_limit_mib;
  for (const auto& t : req.sets) common.sets.push_back(t.value);
  auto options = compile_options(common, probe);
  if (!options) return std::nullopt;
  auto model = compile_and_verify(file, *options, probe);
  digest = sources_digest(probe);
  return model;
}

}  // namespace

std::optional<Plan> make_plan(const Request& req, Session& s) {
  auto axes = parse_axes(req, s);
  auto sel = parse_selections(req, s);
  if (!axes || !sel || !check_sampling(req, *axes, s)) return std::nullopt;
  Plan plan;
  plan.params = *axes;
  plan.samples = req.samples;
  plan.seed = req.seed;
  for (const auto& c : req.cases) plan.cases.push_back(c.value);
  for (const auto& t : req.sets) plan.sets.push_back(t.value);
  plan.solver = req.solver;
  plan.threshold = req.threshold;
  plan.under_relaxation = req.under_relaxation;
  plan.tolerance = req.tolerance;
  plan.max_iterations = req.max_iterations;
  plan.expansion_limit = req.expansion_limit;
  plan.memory_limit_mib = req.memory_limit_mib;
  bool ok = true;
  std::map<std::string, bool> seen;
  for (const auto& f : req.files) {
    FilePlan fp{f.value, {}, {}};
    if (auto model = discover(f.value, req, fp.digest)) {
      fp.variants = file_variants(*model, f.value, *sel, seen, s, ok);
      check_names(*model, f.value, req, plan.params, s, ok);
    } else {
      // Not compilable as it stands: enumerate the choices that were named explicitly.
      for (const auto& [name, choices] : sel->named)
        if (!choices.first.empty()) {
          fp.variants.push_back({name, choices.first});
          seen[name] = true;
        }
    }
    plan.files.push_back(std::move(fp));
  }
  for (const auto& [name, choices] : sel->named)
    if (!seen[name]) {
      s.diags()
          .emit(Code::bad_option_value, choices.second,
                fmt::format("no file of the batch has a variant `{}`", name), "no such variant")
          .help("`sinew ir FILE` lists a model's variants");
      ok = false;
    }
  if (!ok) return std::nullopt;
  // Products of axes may be huge: count with a cap instead of overflowing.
  double total = 0;
  for (size_t i = 0; i < plan.files.size(); ++i) {
    double n = std::max<double>(1.0, static_cast<double>(plan.samples));
    for (const auto& p : plan.params) n *= p.sampled() ? 1.0 : static_cast<double>(p.values.size());
    for (const auto& v : plan.files[i].variants) n *= static_cast<double>(v.choices.size());
    total += n;
  }
  if (total > static_cast<double>(kMaxRuns)) {
    s.diags().emit_global(
        Code::bad_batch_param,
        fmt::format("the batch has {:.3g} runs; at most {} are allowed", total, kMaxRuns));
    return std::nullopt;
  }
  return plan;
}

}  // namespace sinew::cli::batch
