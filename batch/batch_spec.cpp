#include "batch/batch_spec.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "report/csv_tables.hpp"

namespace sinew::cli::batch {
namespace {

using Json = nlohmann::ordered_json;
using support::Code;

const std::vector<std::string> kKeys = {"files",
                                        "params",
                                        "variants",
                                        "sets",
                                        "cases",
                                        "sample",
                                        "seed",
                                        "solver",
                                        "threshold_N",
                                        "under_relaxation",
                                        "max_iterations",
                                        "format",
                                        "output",
                                        "jobs",
                                        "shard",
                                        "tolerance_N",
                                        "table",
                                        "expansion_limit",
                                        "memory_limit_MiB"};

struct Reader {
  Session& session;
  support::FileId file;
  std::string_view text;
  std::string folder;
  bool ok = true;

  // The span of `"key"` in the spec (the first occurrence), for carets.
  support::Span at(const std::string& key) const {
    std::string quoted = "\"" + key + "\"";
    size_t pos = text.find(quoted);
    if (pos == std::string_view::npos) return {file, 0, 1};
    return {file, static_cast<uint32_t>(pos), static_cast<uint32_t>(pos + quoted.size())};
  }
  void error(const std::string& key, std::string message, std::string label = "") {
    session.diags().emit(Code::bad_batch_spec, at(key), std::move(message), std::move(label));
    ok = false;
  }
  Text text_of(const std::string& key, std::string value) const {
    return {std::move(value), at(key)};
  }
};

// A JSON scalar as option text: strings as they are, numbers in shortest form.
std::optional<std::string> scalar_text(const Json& j) {
  if (j.is_string()) return j.get<std::string>();
  if (j.is_number_integer()) return std::to_string(j.get<long long>());
  if (j.is_number()) return fmt::format("{}", j.get<double>());
  return std::nullopt;
}

void read_files(const Json& j, Reader& r, Request& req) {
  if (!j.is_array()) return r.error("files", "`files` must be an array of paths", "not an array");
  for (const auto& f : j) {
    if (!f.is_string()) return r.error("files", "`files` must be an array of paths", "not a path");
    std::filesystem::path p = f.get<std::string>();
    if (p.is_relative() && !r.folder.empty()) p = std::filesystem::path(r.folder) / p;
    req.files.push_back(r.text_of("files", p.lexically_normal().string()));
  }
}

void read_params(const Json& j, Reader& r, Request& req) {
  if (!j.is_object())
    return r.error("params", "`params` must be an object NAME: VALUES", "not an object");
  for (const auto& [name, v] : j.items()) {
    std::string values;
    if (v.is_array()) {
      for (const auto& item : v) {
        auto t = scalar_text(item);
        if (!t)
          return r.error(name,
                         fmt::format("`{}` lists a value that is not a number or string", name));
        values += (values.empty() ? "" : ",") + *t;
      }
    } else if (auto t = scalar_text(v)) {
      values = *t;
    } else {
      return r.error(name, fmt::format("`{}` must be a string or an array", name));
    }
    req.params.push_back(r.text_of(name, name + "=" + values));
  }
}

void read_variants(const Json& j, Reader& r, Request& req) {
  if (j.is_string() && j.get<std::string>() == "all") {
    req.variants.push_back(r.text_of("variants", "all"));
    return;
  }
  if (!j.is_object())
    return r.error("variants", "`variants` must be \"all\" or an object NAME: CHOICES");
  for (const auto& [name, v] : j.items()) {
    std::string choices;
    if (v.is_string()) {
      choices = v.get<std::string>();
    } else if (v.is_array()) {
      for (const auto& c : v) {
        if (!c.is_string())
          return r.error(name, fmt::format("the choices of `{}` must be strings", name));
        choices += (choices.empty() ? "" : ",") + c.get<std::string>();
      }
    } else {
      return r.error(name, fmt::format("`{}` must be \"all\" or an array of choices", name));
    }
    req.variants.push_back(r.text_of(name, name + "=" + choices));
  }
}

void read_sets(const Json& j, Reader& r, Request& req) {
  if (!j.is_object())
    return r.error("sets", "`sets` must be an object NAME: VALUE", "not an object");
  for (const auto& [name, v] : j.items()) {
    auto t = scalar_text(v);
    if (!t) return r.error(name, fmt::format("`{}` must be a number or a string", name));
    req.sets.push_back(r.text_of(name, name + "=" + *t));
  }
}

template <class T>
std::optional<T> number(const Json& j, const std::string& key, Reader& r) {
  bool fits = std::is_integral_v<T>
                  ? j.is_number_unsigned() || (j.is_number_integer() && j.get<long long>() >= 0)
                  : j.is_number();
  if (!fits) {
    r.error(key, fmt::format("`{}` must be a {}number", key,
                             std::is_integral_v<T> ? "non-negative whole " : ""));
    return std::nullopt;
  }
  return j.get<T>();
}

// A positive number of newtons, or a fraction in (0, 1]: what the command line also checks.
std::optional<double> positive(const Json& j, const std::string& key, Reader& r, double most) {
  auto n = number<double>(j, key, r);
  if (n && !(*n > 0 && *n <= most)) {
    r.error(key,
            most < HUGE_VAL ? fmt::format("`{}` must be in (0, {}]", key, most)
                            : fmt::format("`{}` must be a positive number of newtons", key),
            fmt::format("{} here", *n));
    return std::nullopt;
  }
  return n;
}

std::optional<std::string> text_value(const Json& j, const std::string& key, Reader& r) {
  if (j.is_string()) return j.get<std::string>();
  r.error(key, fmt::format("`{}` must be a string", key), "not a string");
  return std::nullopt;
}

void read_key(const std::string& key, const Json& v, Reader& r, Request& req, SpecSettings& out) {
  if (key == "files") return read_files(v, r, req);
  if (key == "params") return read_params(v, r, req);
  if (key == "variants") return read_variants(v, r, req);
  if (key == "sets") return read_sets(v, r, req);
  if (key == "cases") {
    if (!v.is_array()) return r.error(key, "`cases` must be an array of names");
    for (const auto& c : v)
      if (auto s = text_value(c, key, r)) req.cases.push_back(r.text_of(key, *s));
    return;
  }
  if (key == "sample") {
    if (auto n = number<size_t>(v, key, r)) req.samples = *n;
  } else if (key == "seed") {
    if (auto n = number<uint64_t>(v, key, r)) req.seed = *n;
  } else if (key == "jobs") {
    if (auto n = number<unsigned>(v, key, r)) out.jobs = *n;
  } else if (key == "max_iterations") {
    if (auto n = number<unsigned>(v, key, r)) req.max_iterations = static_cast<int>(*n);
  } else if (key == "expansion_limit" || key == "memory_limit_MiB") {
    // As --expansion-limit and --memory-limit: a whole number from 1 (bounds as the CLI's).
    const size_t most = key == "expansion_limit" ? size_t{1} << 40 : size_t{1} << 24;
    auto n = number<size_t>(v, key, r);
    if (n && (*n < 1 || *n > most))
      r.error(key, fmt::format("`{}` must be in [1, {}]", key, most), fmt::format("{} here", *n));
    else if (n)
      (key == "expansion_limit" ? req.expansion_limit : req.memory_limit_mib) = *n;
  } else if (key == "threshold_N") {
    if (auto n = positive(v, key, r, HUGE_VAL)) req.threshold = *n;
  } else if (key == "tolerance_N") {
    if (auto n = positive(v, key, r, HUGE_VAL)) req.tolerance = *n;
  } else if (key == "under_relaxation") {
    if (auto n = positive(v, key, r, 1.0)) req.under_relaxation = *n;
  } else if (key == "solver") {
    auto s = text_value(v, key, r);
    if (s && *s != "newton" && *s != "relax") r.error(key, "`solver` is \"newton\" or \"relax\"");
    if (s) req.solver = *s;
  } else if (key == "format") {
    auto s = text_value(v, key, r);
    if (s && *s != "csv" && *s != "jsonl") r.error(key, "`format` is \"csv\" or \"jsonl\"");
    out.format = s;
  } else if (key == "output") {
    out.output = text_value(v, key, r);
  } else if (key == "shard") {
    out.shard = text_value(v, key, r);
  } else if (key == "table") {
    auto s = text_value(v, key, r);
    const auto& names = csv_table_names();
    if (s && std::find(names.begin(), names.end(), *s) == names.end())
      r.error(key, fmt::format("`table` is one of {}", fmt::join(names, ", ")));
    out.table = s;
  }
}

}  // namespace

bool read_spec(const std::string& path, Session& session, Request& req, SpecSettings& settings) {
  support::LoadError err = support::LoadError::none;
  support::FileId file = session.sources().load(path, &err);
  if (err != support::LoadError::none || !file.valid()) {
    Code code = err == support::LoadError::is_directory ? Code::file_is_directory
                : err == support::LoadError::not_found  ? Code::file_not_found
                                                        : Code::file_unreadable;
    session.diags().emit_global(code, fmt::format("cannot read the batch spec `{}`", path));
    return false;
  }
  Reader r{session, file, session.sources().file(file).text(),
           std::filesystem::path(path).parent_path().string()};
  Json j;
  try {
    j = Json::parse(r.text);
  } catch (const nlohmann::json::parse_error& e) {
    auto at = static_cast<uint32_t>(std::min<size_t>(e.byte ? e.byte - 1 : 0, r.text.size()));
    session.diags().emit(Code::bad_batch_spec, {file, at, at + 1},
                         "the batch spec is not valid JSON", "here");
    return false;
  }
  if (!j.is_object()) {
    session.diags().emit(Code::bad_batch_spec, {file, 0, 1},
                         "the batch spec must be a JSON object");
    return false;
  }
  for (const auto& [key, value] : j.items()) {
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
      auto d = session.diags().emit(Code::bad_batch_spec, r.at(key),
                                    fmt::format("unknown key `{}` in the batch spec", key),
                                    "unknown key");
      if (auto guess = support::closest_name(key, kKeys))
        d.help(fmt::format("did you mean `{}`?", *guess));
      r.ok = false;
      continue;
    }
    read_key(key, value, r, req, settings);
  }
  return r.ok;
}

}  // namespace sinew::cli::batch
