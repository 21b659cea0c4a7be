#include "lint/context.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

namespace sinew::lint {
namespace {

namespace fs = std::filesystem;

// Every file that a span of the model points into, in id order.
std::vector<support::FileId> model_files(const ir::Model& m) {
  std::set<int32_t> ids;
  for (const auto& p : m.provenance) {
    if (p.span.valid()) ids.insert(p.span.file.value);
    for (const auto& f : p.frames)
      if (f.span.valid()) ids.insert(f.span.file.value);
  }
  std::vector<support::FileId> out;
  for (int32_t id : ids) out.push_back(support::FileId{id});
  return out;
}

bool every_case_holds_bones(const ir::Model& m) {
  if (m.cases.empty()) return false;
  return std::all_of(m.cases.begin(), m.cases.end(),
                     [](const ir::LoadCase& c) { return c.mode == ir::ProblemMode::forces; });
}

// Imports are loaded by canonical path; compare like with like.
std::string canonical(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::path(path), ec);
  return ec ? fs::path(path).lexically_normal().generic_string() : p.generic_string();
}

bool is_under(const std::string& path, const std::string& dir) {
  fs::path rel = fs::path(path).lexically_relative(dir);
  return !rel.empty() && *rel.begin() != "..";
}

double norm(const ir::Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

}  // namespace

Context::Context(const ir::Model& model, support::DiagnosticEngine& diags,
                 const std::vector<std::string>& library_dirs)
    : model_(model), diags_(diags) {
  for (const auto& dir : library_dirs) library_dirs_.push_back(canonical(dir));
  size_t n = model.nodes.size();
  held_.assign(n, false);
  loaded_.assign(n, false);
  incident_.resize(n);
  for (size_t i = 0; i < n; ++i) held_[i] = model.nodes[i].kind == ir::NodeKind::grounded;
  bool bones_held = every_case_holds_bones(model);
  for (size_t e = 0; e < model.elements.size(); ++e) {
    const ir::Element& el = model.elements[e];
    for (ir::NodeId id : el.path) {
      if (id.index() >= n) continue;
      auto& list = incident_[id.index()];
      ir::ElementId eid(static_cast<int32_t>(e));
      if (list.empty() || list.back() != eid) list.push_back(eid);
      if (bones_held && el.kind == ir::ElementKind::bone) held_[id.index()] = true;
    }
  }
  for (auto& list : incident_) {  // a path may revisit a node: keep each element once
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  for (const auto& c : model.cases)
    for (const auto& load : c.loads)
      if (load.node.index() < n && norm(load.force) > 0) loaded_[load.node.index()] = true;
  suppressions_.scan(model_files(model), diags.sources(), diags);
}

bool Context::in_library(support::FileId file) {
  if (library_dirs_.empty() || !file.valid()) return false;
  auto [it, fresh] = in_library_.try_emplace(file.value, false);
  if (fresh) {
    const std::string& path = diags_.sources().file(file).path();
    std::string p = canonical(path);
    it->second = std::any_of(library_dirs_.begin(), library_dirs_.end(),
                             [&](const std::string& dir) { return is_under(p, dir); });
  }
  return it->second;
}

support::Span Context::user_span(const ir::Provenance& prov) {
  if (!prov.span.valid() || !in_library(prov.span.file)) return prov.span;
  // The innermost frame in a user file, but not the `import` that read the library: a finding
  // reached only through the import is about the library itself.
  for (const auto& frame : prov.frames) {
    if (!frame.span.valid() || in_library(frame.span.file)) continue;
    std::string_view text = diags_.sources().file(frame.span.file).text();
    if (text.substr(frame.span.begin).starts_with("import")) continue;
    return frame.span;
  }
  return {};
}

void Context::report(const Finding& f) {
  const ir::Provenance* prov = nullptr;
  if (f.where.valid() && f.where.index() < model_.provenance.size())
    prov = &model_.provenance[f.where.index()];
  support::Span span = prov ? user_span(*prov) : support::Span{};
  if (prov && prov->span.valid() && !span.valid()) return;  // the library's own, not the user's
  auto b = span.valid() ? diags_.emit(f.code, span, f.message, f.label)
                        : diags_.emit_global(f.code, f.message);
  if (span.valid()) {
    for (const auto& [id, text] : f.related) {
      if (!id.valid() || id.index() >= model_.provenance.size()) continue;
      const auto& other = model_.provenance[id.index()].span;
      if (other.valid()) b.label(other, text);
    }
  }
  for (const auto& note : f.notes) b.note(note);
  if (!f.help.empty()) b.help(f.help);
  if (prov)
    for (const auto& frame : prov->frames)
      b.note(frame.what, frame.span.valid() ? std::optional(frame.span) : std::nullopt);
  // An allow comment at the statement or at any instantiation that led to it suppresses.
  bool allowed = suppressions_.allows(f.code, span, diags_.sources());
  if (prov)
    for (const auto& frame : prov->frames)
      allowed = allowed || suppressions_.allows(f.code, frame.span, diags_.sources());
  if (allowed) b.suppress();
}

double axial_stiffness(const ir::Element& e) {
  if (e.law.ea > 0) return e.law.ea;
  return e.modulus * std::numbers::pi * e.radius * e.radius;
}

double distance(const ir::Vec3& a, const ir::Vec3& b) {
  return norm({a[0] - b[0], a[1] - b[1], a[2] - b[2]});
}

std::string quoted(const std::string& name, size_t index) {
  return name.empty() ? "#" + std::to_string(index) : "`" + name + "`";
}

}  // namespace sinew::lint
