// DocumentIndex::describe: the hover text of a name, from its statement and the verified IR.
#include <fmt/format.h>

#include <filesystem>

#include "engine/document_index.hpp"
#include "frontend/units.hpp"

namespace sinew::engine {
namespace {

std::string vec(const ir::Vec3& v) { return fmt::format("({:g}, {:g}, {:g})", v[0], v[1], v[2]); }

std::string origin(const ir::Model& m, ir::ProvId prov) {
  if (!prov.valid() || prov.index() >= m.provenance.size()) return {};
  std::string out;
  for (const auto& f : m.prov(prov).frames) out += "\n- " + f.what;
  return out.empty() ? out : "\n\ngenerated:" + out;
}

std::string node_text(const ir::Model& m, const ir::Node& n) {
  std::string out = fmt::format("{} node at {} mm, radius {:g} mm", ir::to_string(n.kind),
                                vec(n.position), n.radius);
  if (n.bone) out += fmt::format(", on bone `{}` at t = {:g}", m.element(*n.bone).name, n.t);
  return out + origin(m, n.prov);
}

std::string element_text(const ir::Model& m, const ir::Element& e) {
  std::string path;
  for (auto id : e.path) path += (path.empty() ? "" : " -> ") + m.node(id).name;
  return fmt::format(
             "{} {}: rest length {:g} mm, E {:g} N/mm², radius {:g} mm, EA {:g} N, "
             "law `{}`",
             ir::to_string(e.kind), path, e.rest_length, e.modulus, e.radius, e.law.ea,
             ir::to_string(e.law.kind)) +
         origin(m, e.prov);
}

std::string surface_text(const ir::Model& m, const ir::Surface& s) {
  return fmt::format("{} of radius {:g} mm, {} {} mm", ir::to_string(s.kind), s.radius,
                     s.kind == ir::SurfaceKind::sphere ? "centre" : "through", vec(s.center)) +
         origin(m, s.prov);
}

std::string param_text(const ir::Param& p) {
  auto unit = frontend::find_unit(p.unit);
  if (p.unit.empty() || !unit) return fmt::format("value {:g}", p.value);
  std::string internal = frontend::internal_unit(unit->dim);
  std::string out = fmt::format("value {:g} {}", p.value / unit->to_internal, p.unit);
  if (internal != p.unit) out += fmt::format(" (= {:g} {})", p.value, internal);
  return out;
}

// The IR's facts about `name` (as written at the use, or at the definition), if any.
std::string ir_text(const ir::Model& m, const NameDef& def, const std::string& name) {
  switch (def.kind) {
    case NameKind::node:
      if (auto id = m.find_node(name)) return node_text(m, m.node(*id));
      break;
    case NameKind::element:
      if (auto id = m.find_element(name)) return element_text(m, m.element(*id));
      break;
    case NameKind::surface:
      for (const auto& s : m.surfaces)
        if (s.name == name) return surface_text(m, s);
      break;
    case NameKind::param:
      for (const auto& p : m.params)
        if (p.name == name) return param_text(p);
      break;
    case NameKind::variant:
      for (const auto& v : m.variants)
        if (v.name == name) return fmt::format("chosen: `{}`", v.chosen);
      break;
    default:
      break;
  }
  return {};
}

// The IR names that start with `prefix`, of nodes, elements and surfaces: what a loop's `J[i]`
// or an instance `radial` generated.
// With `suffix`: the names that end with it (a submodel body's `GC` as `radial.GC`, `ulnar.GC`).
std::string generated(const ir::Model& m, const std::string& prefix, bool suffix = false) {
  std::vector<std::string> names;
  auto add = [&](const std::string& name) {
    const bool match =
        suffix ? name.size() > prefix.size() &&
                     name.compare(name.size() - prefix.size(), prefix.size(), prefix) == 0
               : name.compare(0, prefix.size(), prefix) == 0;
    if (match) names.push_back(name);
  };
  for (const auto& n : m.nodes) add(n.name);
  for (const auto& e : m.elements) add(e.name);
  for (const auto& s : m.surfaces) add(s.name);
  if (names.empty()) return {};
  std::string out =
      fmt::format("generates {} entit{}: ", names.size(), names.size() == 1 ? "y" : "ies");
  for (size_t i = 0; i < names.size() && i < 8; ++i) out += (i ? ", `" : "`") + names[i] + "`";
  return out + (names.size() > 8 ? ", ..." : "");
}

// An element's tension and length in the first solved case (the server's `solve` option).
std::string solved_text(const ir::Model& m, const std::vector<runtime::CaseResult>& solved,
                        const NameDef& def, std::string_view written_at_use) {
  if (solved.empty()) return {};
  auto id = m.find_element(std::string(written_at_use.empty() ? def.written : written_at_use));
  if (!id) id = m.find_element(def.written);
  if (!id) return {};
  const runtime::CaseResult& first = solved.front();
  if (!first.report.converged() || id->index() >= first.elements.size())
    return fmt::format("\n\ncase `{}`: not solved ({})", first.name,
                       runtime::to_string(first.report.status));
  const runtime::ElementResult& r = first.elements[id->index()];
  return fmt::format("\n\ncase `{}`: tension {:.6g} N, length {:.6g} mm{}", first.name, r.tension,
                     r.length, r.slack ? " (slack)" : "");
}

}  // namespace

std::string DocumentIndex::describe(const NameDef& def, std::string_view written_at_use) const {
  const support::SourceManager& sm = checked_.session->sources();
  const support::SourceFile& file = sm.file(def.stmt_span.file);
  std::string out = fmt::format("**{}** `{}`", to_string(def.kind), def.written);
  if (!def.head.empty()) out += fmt::format(" ({})", def.head);
  if (checked_.model) {
    std::string facts;
    if (!written_at_use.empty()) facts = ir_text(*checked_.model, def, std::string(written_at_use));
    if (facts.empty()) facts = ir_text(*checked_.model, def, def.written);
    if (facts.empty() && (def.kind == NameKind::instance || def.kind == NameKind::mirror))
      facts = generated(*checked_.model, def.name + ".");
    else if (facts.empty() && def.written.find('[') != std::string::npos)
      facts = generated(*checked_.model, def.name + "[");
    if (facts.empty() && def.kind == NameKind::let)
      for (const frontend::LetValue& v : checked_.let_values)
        if (v.span == def.name_span) facts = "value " + v.text;
    if (facts.empty() && def.kind <= NameKind::surface)
      facts = generated(*checked_.model, "." + def.written, true);
    if (!facts.empty()) out += "\n\n" + facts;
    if (def.kind == NameKind::element)
      out += solved_text(*checked_.model, checked_.solved, def, written_at_use);
  }
  const support::LineCol at = file.line_col(def.stmt_span.begin);
  std::string_view line = file.line_text(at.line);
  if (line.size() > 200) line = line.substr(0, 200);
  out += fmt::format("\n\n```sinew\n{}\n```\n\ndefined at {}:{}", line,
                     std::filesystem::path(file.path()).filename().string(), at.line);
  return out;
}

}  // namespace sinew::engine
