#include "ir/print.hpp"

#include <fmt/format.h>

#include <iterator>

namespace sinew::ir {
namespace {

std::string vec(const Vec3& v) { return fmt::format("({}, {}, {})", v[0], v[1], v[2]); }
bool is_zero(const Vec3& v) { return v[0] == 0 && v[1] == 0 && v[2] == 0; }

class Printer {
 public:
  Printer(const Model& m, bool locations, const support::SourceManager* sm)
      : m_(m), locations_(locations), sm_(sm) {}

  std::string run() {
    line("ir \"{}\"", m_.source);
    for (size_t i = 0; i < m_.nodes.size(); ++i) node(i);
    for (size_t i = 0; i < m_.elements.size(); ++i) element(i);
    for (size_t i = 0; i < m_.surfaces.size(); ++i) surface(i);
    for (size_t i = 0; i < m_.cases.size(); ++i) load_case(i);
    for (ElementId r : m_.reports) line("report {}", ref(r));
    for (size_t i = 0; i < m_.params.size(); ++i) param(i);
    for (size_t i = 0; i < m_.variants.size(); ++i) variant(i);
    for (size_t i = 0; i < m_.submodels.size(); ++i) submodel(i);
    for (size_t i = 0; i < m_.mirrors.size(); ++i) mirror(i);
    return std::move(out_);
  }

 private:
  template <class... Args>
  void line(fmt::format_string<Args...> f, Args&&... args) {
    fmt::format_to(std::back_inserter(out_), f, std::forward<Args>(args)...);
    out_ += '\n';
  }

  // `#3 `name`` for references; ids out of range print as `#3 ?` (the verifier reports them).
  template <class IdT, class Vec>
  static std::string ref_in(IdT id, const Vec& items) {
    if (!id.valid() || id.index() >= items.size()) return fmt::format("#{} ?", id.value);
    return fmt::format("#{} `{}`", id.value, items[id.index()].name);
  }
  std::string ref(NodeId id) const { return ref_in(id, m_.nodes); }
  std::string ref(ElementId id) const { return ref_in(id, m_.elements); }
  std::string ref(SurfaceId id) const { return ref_in(id, m_.surfaces); }

  std::string where(const support::Span& s) const {
    if (!s.valid()) return "<generated>";
    if (sm_ && static_cast<size_t>(s.file.value) < sm_->size()) {
      const auto& f = sm_->file(s.file);
      if (s.begin <= f.text().size()) {
        auto lc = f.line_col(s.begin);
        return fmt::format("{}:{}:{}", f.path(), lc.line, lc.column);
      }
    }
    return fmt::format("file#{}[{}..{})", s.file.value, s.begin, s.end);
  }

  // Appends ` @ file:line:col` to the entity line just written, then its frames.
  void locate(ProvId prov) {
    if (!locations_) return;
    out_.pop_back();
    if (!prov.valid() || prov.index() >= m_.provenance.size()) {
      out_ += fmt::format(" @ prov #{} ?\n", prov.value);
      return;
    }
    const Provenance& p = m_.prov(prov);
    out_ += fmt::format(" @ {}\n", where(p.span));
    for (const Frame& f : p.frames) line("  via {} @ {}", f.what, where(f.span));
  }

  void node(size_t i) {
    const Node& n = m_.nodes[i];
    std::string extra;
    bool axial = n.kind == NodeKind::hinge || n.kind == NodeKind::slider;
    if (axial || !is_zero(n.axis)) extra += " axis " + vec(n.axis);
    if (!is_zero(n.flexion)) extra += " flexion " + vec(n.flexion);  // declared `flexion=`
    if (n.bone) extra += " bone " + ref(*n.bone);
    if (n.kind == NodeKind::insertion || n.t != 0) extra += fmt::format(" t {}", n.t);
    if (!n.contacts.empty()) {
      extra += " contacts [";
      for (size_t k = 0; k < n.contacts.size(); ++k) extra += (k ? ", " : "") + ref(n.contacts[k]);
      extra += "]";
    }
    line("node #{} `{}` {} position {} radius {}{}", i, n.name, to_string(n.kind), vec(n.position),
         n.radius, extra);
    locate(n.prov);
  }

  void element(size_t i) {
    const Element& e = m_.elements[i];
    std::string path;
    for (size_t k = 0; k < e.path.size(); ++k) path += (k ? ", " : "") + ref(e.path[k]);
    line("element #{} `{}` {} path [{}] rest_length {} modulus {} radius {} law {} ea {}", i,
         e.name, to_string(e.kind), path, e.rest_length, e.modulus, e.radius, to_string(e.law.kind),
         e.law.ea);
    locate(e.prov);
    law_details(e.law);
    for (const Wrap& w : e.wraps)
      line("  wrap segment {} surface {} side {:+}", w.segment, ref(w.surface), int{w.side});
  }

  void law_details(const Law& law) {
    if (!law.params.empty()) line("  params [{}]", fmt::join(law.params, ", "));
    if (!law.points.empty()) {
      std::string pts;
      for (size_t k = 0; k < law.points.size(); ++k)
        pts += fmt::format("{}({}, {})", k ? ", " : "", law.points[k][0], law.points[k][1]);
      line("  points [{}]", pts);
    }
    if (law.constant_volume) line("  constant_volume");
  }

  void surface(size_t i) {
    const Surface& s = m_.surfaces[i];
    std::string extra;
    if (s.kind == SurfaceKind::cylinder || !is_zero(s.axis)) extra += " axis " + vec(s.axis);
    if (s.anchor_a) extra += " anchor_a " + ref(*s.anchor_a);
    if (s.anchor_b) extra += " anchor_b " + ref(*s.anchor_b);
    line("surface #{} `{}` {} center {} radius {}{}", i, s.name, to_string(s.kind), vec(s.center),
         s.radius, extra);
    locate(s.prov);
  }

  void load_case(size_t i) {
    const LoadCase& c = m_.cases[i];
    line("case #{} `{}` {}", i, c.name, to_string(c.mode));
    locate(c.prov);
    for (const MuscleSetting& ms : c.muscles) {
      std::string extra;
      if (ms.force) extra += fmt::format(" force {}", *ms.force);
      if (ms.rest_length) extra += fmt::format(" rest_length {}", *ms.rest_length);
      if (ms.activation) extra += fmt::format(" activation {}", *ms.activation);
      line("  muscle {}{}", ref(ms.element), extra);
    }
    for (const PointLoad& pl : c.loads) line("  load {} force {}", ref(pl.node), vec(pl.force));
  }

  void param(size_t i) {
    const Param& p = m_.params[i];
    // In the unit it was written in (`1 cm`, not the internal 10 with "cm"); 15 digits drop
    // the conversion's last-bit noise (30 deg is 0.5235987755982988 rad).
    const std::string value =
        p.scale == 1 ? fmt::format("{}", p.value) : fmt::format("{:.15g}", p.value / p.scale);
    line("param #{} `{}` = {}{}{}{}", i, p.name, value, p.unit.empty() ? "" : " ", p.unit,
         p.used ? "" : " unused");
    locate(p.prov);
  }

  void variant(size_t i) {
    const Variant& v = m_.variants[i];
    line("variant #{} `{}` choices [{}] chosen {}{}", i, v.name, fmt::join(v.choices, ", "),
         v.chosen, v.used ? "" : " unused");
    locate(v.prov);
  }

  void submodel(size_t i) {
    const Submodel& s = m_.submodels[i];
    line("submodel #{} `{}`{}", i, s.name, s.used ? "" : " unused");
    locate(s.prov);
  }

  void mirror(size_t i) {
    const Mirror& mi = m_.mirrors[i];
    line("mirror #{} `{}` plane point {} normal {}", i, mi.name, vec(mi.plane_point),
         vec(mi.plane_normal));
    locate(mi.prov);
    for (const auto& p : mi.nodes) line("  pair {} {}", ref(p[0]), ref(p[1]));
    for (const auto& p : mi.elements) line("  pair {} {}", ref(p[0]), ref(p[1]));
  }

  const Model& m_;
  bool locations_;
  const support::SourceManager* sm_;
  std::string out_;
};

}  // namespace

std::string print(const Model& model, bool with_locations, const support::SourceManager* sources) {
  return Printer(model, with_locations, sources).run();
}

}  // namespace sinew::ir
