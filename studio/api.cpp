#include "studio/api.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/documents.hpp"
#include "engine/pipeline.hpp"
#include "frontend/units.hpp"
#include "grammar/syntax.hpp"
#include "ir/json.hpp"
#include "report/output.hpp"
#include "report/results.hpp"
#include "studio/move.hpp"
#include "support/json_depth.hpp"
#include "support/render.hpp"

namespace sinew::studio {
namespace {

using engine::CommonOptions;
using engine::Session;
using nlohmann::json;

// The body as an object; nullopt when it is not one, or nests deeper than kMaxJsonDepth (a
// deeper value would overflow the stack when dumped or copied).
std::optional<json> parse(const std::string& body) {
  if (support::json_too_deep(body)) return std::nullopt;
  json j = json::parse(body, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

std::string text_of(const json& j, const char* key) {
  auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// The params as the page shows them: each value in its declared unit.
std::string params_json(const std::optional<ir::Model>& model) {
  json out = json::array();
  if (!model) return out.dump();
  for (const auto& p : model->params) {
    auto unit = frontend::find_unit(p.unit);
    const double shown = unit && !p.unit.empty() ? p.value / unit->to_internal : p.value;
    out.push_back({{"name", p.name}, {"value", shown}, {"unit", p.unit}, {"used", p.used}});
  }
  return out.dump();
}

std::string ir_json(const std::optional<ir::Model>& model, const support::SourceManager& sm) {
  return model ? ir::to_json(*model, &sm) : std::string("null");
}

// `NAME=VALUE` options from a JSON object of strings (or numbers), as the CLI's --set takes.
std::vector<std::string> assignments(const json& request, const char* key) {
  std::vector<std::string> out;
  auto it = request.find(key);
  if (it == request.end() || !it->is_object()) return out;
  for (const auto& [name, value] : it->items())
    out.push_back(name + "=" + (value.is_string() ? value.get<std::string>() : value.dump()));
  return out;
}

// The case named `name` (empty: the first one); nullopt inside when the model has none.
std::optional<std::optional<ir::CaseId>> find_case(const ir::Model& m, const std::string& name) {
  if (m.cases.empty()) {
    if (name.empty() || name == "default") return std::optional<ir::CaseId>();
    return std::nullopt;
  }
  if (name.empty()) return std::optional<ir::CaseId>(ir::CaseId(0));
  auto it = std::find_if(m.cases.begin(), m.cases.end(), [&](auto& c) { return c.name == name; });
  if (it == m.cases.end()) return std::nullopt;
  return std::optional<ir::CaseId>(ir::CaseId(static_cast<int32_t>(it - m.cases.begin())));
}

std::string solve_result(const ir::Model& model, const json& request, const CommonOptions& common,
                         Session& session) {
  const std::string name = text_of(request, "case");
  auto which = find_case(model, name);
  if (!which) {
    session.diags().emit_global(support::Code::bad_option_value,
                                "`" + model.source + "` has no case `" + name + "`");
    return "null";
  }
  std::string solver = text_of(request, "solver");
  if (solver != "relax") solver = "newton";
  const runtime::SolverOptions options = engine::solver_options(common, solver);
  std::vector<runtime::CaseResult> results;
  results.push_back(engine::solve_and_report(model, *which, options, session.diags()));
  return cli::render_json(model, results);
}

// The request's text compiled as `sinew run --set ... --variant ...` compiles it.
struct Compiled {
  Session session;
  support::FileId file;
  CommonOptions common;
  std::optional<ir::Model> model;
};

void compile_request(const json& request, const std::string& key, Compiled& out) {
  out.file = out.session.sources().add(key, text_of(request, "text"));
  out.common.sets = assignments(request, "sets");
  out.common.variants = assignments(request, "variants");
  if (auto options = engine::command_options(out.common, out.session))
    out.model = engine::compile_and_verify(out.file, *options, out.session);
}

// A position of a node: 3 finite numbers of at most kMaxPositionMm each (1 km is no hand).
constexpr double kMaxPositionMm = 1e6;

std::optional<ir::Vec3> vec_of(const json& j, const char* key) {
  auto it = j.find(key);
  if (it == j.end() || !it->is_array() || it->size() != 3) return std::nullopt;
  ir::Vec3 v{};
  for (size_t i = 0; i < 3; ++i) {
    if (!(*it)[i].is_number()) return std::nullopt;
    v[i] = (*it)[i].get<double>();
    if (!std::isfinite(v[i]) || std::abs(v[i]) > kMaxPositionMm) return std::nullopt;
  }
  return v;
}

// An edit as the page applies it: 1-based lines and columns in code points (docs/cli.md).
json edit_json(const TextEdit& e, const support::SourceFile& f) {
  auto a = f.line_col(e.span.begin), b = f.line_col(e.span.end);
  return json{{"line_start", a.line},   {"column_start", a.column},     {"line_end", b.line},
              {"column_end", b.column}, {"replacement", e.replacement}, {"param", e.param}};
}

}  // namespace

Reply not_an_object() {
  return error_reply(400, "the body is not a JSON object (or nests more than " +
                              std::to_string(support::kMaxJsonDepth) + " levels deep)");
}

Reply error_reply(int status, const std::string& message) {
  return Reply{status, json{{"error", message}}.dump()};
}

Reply Api::list_files() const {
  json files = json::array();
  for (const auto& path : files_.given()) files.push_back({{"path", path}, {"writable", true}});
  return Reply{200, json{{"files", files}}.dump()};
}

Reply Api::file(const std::string& path) const {
  auto key = files_.allowed(path, Access::read);
  if (!key) return error_reply(403, "refused: `" + path + "` is not a file given to the studio");
  std::ifstream in(*key, std::ios::binary);
  if (!in) return error_reply(404, "cannot read `" + *key + "`");
  std::ostringstream text;
  text << in.rdbuf();
  json out{
      {"path", *key}, {"text", text.str()}, {"writable", files_.access(*key) == Access::write}};
  return Reply{200, out.dump(-1, ' ', false, json::error_handler_t::replace)};
}

Reply Api::check(const std::string& body) const {
  auto request = parse(body);
  if (!request) return not_an_object();
  auto key = files_.allowed(text_of(*request, "path"), Access::write);
  if (!key) return error_reply(403, "refused: the path is not a file given to the studio");
  engine::DocumentStore store;
  store.open(*key, text_of(*request, "text"), 0);
  engine::CheckedDocument doc = engine::check_document(store, *key);
  const support::SourceManager& sm = doc.session->sources();
  return Reply{200, "{\"diagnostics\":" + support::render_json(doc.diagnostics, sm) + ",\"ir\":" +
                        ir_json(doc.model, sm) + ",\"params\":" + params_json(doc.model) + "}"};
}

Reply Api::solve(const std::string& body) const {
  auto request = parse(body);
  if (!request) return not_an_object();
  auto key = files_.allowed(text_of(*request, "path"), Access::write);
  if (!key) return error_reply(403, "refused: the path is not a file given to the studio");
  Compiled c;
  compile_request(*request, *key, c);
  Session& session = c.session;
  const std::optional<ir::Model>& model = c.model;
  const std::string result = model ? solve_result(*model, *request, c.common, session) : "null";
  const auto diagnostics = session.diags().sorted();
  return Reply{200, "{\"result\":" + result +
                        ",\"diagnostics\":" + support::render_json(diagnostics, session.sources()) +
                        ",\"ir\":" + ir_json(model, session.sources()) +
                        ",\"params\":" + params_json(model) + "}"};
}

Reply Api::move(const std::string& body) const {
  auto request = parse(body);
  if (!request) return not_an_object();
  auto key = files_.allowed(text_of(*request, "path"), Access::write);
  if (!key) return error_reply(403, "refused: the path is not a file given to the studio");
  auto to = vec_of(*request, "position_mm");
  if (!to) return error_reply(400, "position_mm is not 3 numbers of at most 1e6 mm each");
  Compiled c;
  compile_request(*request, *key, c);
  if (!c.model)
    return Reply{200,
                 json{{"edits", json::array()}, {"refusal", "the model does not compile"}}.dump()};
  syntax::File tree;
  grammar::parse(c.file, c.session.sources(), c.session.diags(), tree);
  const MovePlan plan = plan_move(tree, *c.model, text_of(*request, "node"), *to);
  json edits = json::array();
  for (const TextEdit& e : plan.edits)
    edits.push_back(edit_json(e, c.session.sources().file(c.file)));
  return Reply{200, json{{"edits", edits}, {"refusal", plan.refusal}}.dump()};
}

Reply Api::save(const std::string& body) const {
  auto request = parse(body);
  if (!request) return not_an_object();
  const std::string path = text_of(*request, "path");
  auto key = files_.allowed(path, Access::write);
  if (!key) return error_reply(403, "refused: `" + path + "` is not a file given to the studio");
  Session session;
  if (!cli::write_output(text_of(*request, "text"), *key, session))
    return Reply{500, "{\"diagnostics\":" +
                          support::render_json(session.diags().sorted(), session.sources()) + "}"};
  return Reply{200, json{{"saved", *key}}.dump()};
}

}  // namespace sinew::studio
