// sinew::Builder: a model described by calls, written as a sinew script (one statement per
// call, so a diagnostic points at the statement of the caller's entity) and compiled.
#include <fmt/format.h>

#include <cmath>
#include <set>

#include "engine/api_internal.hpp"
#include "grammar/names.hpp"
#include "support/diagnostics.hpp"

namespace sinew {

struct Builder::Impl {
  std::string head;                      ///< surfaces, nodes, elements
  std::vector<std::string> loads;        ///< `load` lines of the case `loaded`
  std::map<std::string, Vec3> position;  ///< nodes with a position, mm
  std::set<std::string> nodes;           ///< every node, insertions included
};

namespace {

/// A number as the script reads it back exactly (shortest round-trip form).
std::string num(double x) {
  if (!std::isfinite(x)) throw Error(fmt::format("a builder value must be finite, got {}", x));
  return fmt::format("{}", x);
}
std::string vec(const Vec3& v) {
  return fmt::format("({}, {}, {})", num(v[0]), num(v[1]), num(v[2]));
}

double distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/// `s` for a message: in backquotes, with control and non-ASCII bytes escaped (\n, \xE9).
std::string shown(const std::string& s) {
  std::string out = "`";
  for (unsigned char c : s) {
    if (c == '\n')
      out += "\\n";
    else if (c < 0x20 || c >= 0x7F)
      out += fmt::format("\\x{:02X}", c);
    else
      out += static_cast<char>(c);
  }
  return out + "`";
}

/// Every string the builder writes into the script is a plain name of the language, so
/// that a call writes exactly one statement and means what it says: checked at the call.
/// `entity`: what is being defined ("node `J`"); `role`: what `name` is to it ("" when it is
/// the entity's own name, else e.g. "its path's node").
void check_name(const std::string& what, const std::string& name, const std::string& entity = "",
                const std::string& role = "") {
  const std::optional<std::string> problem = grammar::name_problem(name);
  if (!problem) return;
  if (role.empty())
    throw Error(fmt::format("{} {}: the name {}", what, shown(name), *problem));
  throw Error(fmt::format("{}: {} {} {}", entity, role, shown(name), *problem));
}

}  // namespace

Builder::Builder() : impl_(std::make_unique<Impl>()) {}
Builder::~Builder() = default;
Builder::Builder(Builder&&) noexcept = default;
Builder& Builder::operator=(Builder&&) noexcept = default;

Builder& Builder::node(const std::string& name, const Vec3& p, const std::string& kind,
                       double radius) {
  check_name("node", name);
  std::string flag;
  if (kind == "grounded")
    flag = " /GROUNDED";
  else if (kind != "free")
    throw Error(
        fmt::format("node `{}`: kind `{}` (free or grounded; hinge() and slider() take an "
                    "axis)",
                    name, kind));
  impl_->head += fmt::format("{} = JOINT {} mm {} mm{}\n", name, vec(p), num(radius), flag);
  impl_->position[name] = p;
  impl_->nodes.insert(name);
  return *this;
}

Builder& Builder::hinge(const std::string& name, const Vec3& p, const Vec3& axis) {
  check_name("hinge", name);
  impl_->head += fmt::format("{} = JOINT {} mm 1 mm /HINGE axis={}\n", name, vec(p), vec(axis));
  impl_->position[name] = p;
  impl_->nodes.insert(name);
  return *this;
}

Builder& Builder::slider(const std::string& name, const Vec3& p, const Vec3& axis) {
  check_name("slider", name);
  impl_->head += fmt::format("{} = JOINT {} mm 1 mm /SLIDER axis={}\n", name, vec(p), vec(axis));
  impl_->position[name] = p;
  impl_->nodes.insert(name);
  return *this;
}

Builder& Builder::insertion(const std::string& name, const std::string& bone, double t) {
  check_name("insertion", name);
  check_name("", bone, "insertion " + shown(name), "its bone");
  impl_->head += fmt::format("{} = JOINT bone={} t={}\n", name, bone, num(t));
  impl_->nodes.insert(name);
  return *this;
}

namespace {

/// The straight start length of `path` through nodes with positions, or 0 when a node has
/// none (an insertion, or a node not given yet).
double start_length(const std::map<std::string, Vec3>& position,
                    const std::vector<std::string>& path) {
  double total = 0;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    auto a = position.find(path[i]), b = position.find(path[i + 1]);
    if (a == position.end() || b == position.end()) return 0;
    total += distance(a->second, b->second);
  }
  return total;
}

/// Why `path` has no start length of its own (start_length() gave 0), for the message of
/// `entity` ("strand `S`"), which must then be given a rest length.
std::string no_start_length(const std::set<std::string>& nodes,
                            const std::map<std::string, Vec3>& position,
                            const std::vector<std::string>& path) {
  for (const std::string& n : path) {
    if (nodes.count(n)) continue;
    std::string out = fmt::format("unknown node {}", shown(n));
    if (auto guess =
            support::closest_name(n, std::vector<std::string>(nodes.begin(), nodes.end())))
      out += fmt::format(" (did you mean `{}`?)", *guess);
    return out + "; add it with node(), hinge() or slider() first";
  }
  for (const std::string& n : path)
    if (!position.count(n))
      return fmt::format(
          "its node {} is an insertion, with no position of its own: give the rest length",
          shown(n));
  return "its path has zero length (its nodes coincide): give the rest length";
}

/// Checks the names of `path` (a path of `entity`) and that it has two nodes or more.
void check_path(const std::string& entity, const std::vector<std::string>& path) {
  for (const std::string& n : path) check_name("", n, entity, "its path's node");
  if (path.size() < 2)
    throw Error(fmt::format("{}: a path needs at least two nodes, got {}", entity, path.size()));
}

std::string element_line(const std::string& name, const std::string& kind,
                         const std::vector<std::string>& path, double rest, double modulus,
                         double radius) {
  std::string line = fmt::format("{} = {} {} {} {} mm {} MPa {} mm", name, kind, path.front(),
                                 path.back(), num(rest), num(modulus), num(radius));
  if (path.size() > 2) {
    std::vector<std::string> via(path.begin() + 1, path.end() - 1);
    line += fmt::format(" via=({})", fmt::join(via, ", "));
  }
  return line;
}

}  // namespace

Builder& Builder::bone(const std::string& name, const std::string& a, const std::string& b,
                       double modulus, double radius) {
  check_name("bone", name);
  const std::string entity = "bone " + shown(name);
  check_name("", a, entity, "its end");
  check_name("", b, entity, "its end");
  const double rest = start_length(impl_->position, {a, b});
  if (rest <= 0) {
    for (const std::string& end : {a, b})
      if (!impl_->position.count(end))
        throw Error(fmt::format(
            "{}: {}", entity,
            impl_->nodes.count(end)
                ? fmt::format("its end {} is an insertion: both ends need positions (node(), "
                              "hinge(), slider())",
                              shown(end))
                : no_start_length(impl_->nodes, impl_->position, {end})));
    throw Error(fmt::format("{}: its ends {} and {} coincide (a bone needs a length)", entity,
                            shown(a), shown(b)));
  }
  impl_->head += element_line(name, "BONE", {a, b}, rest, modulus, radius) + "\n";
  return *this;
}

Builder& Builder::strand(const std::string& name, const std::vector<std::string>& path, double rest,
                         double modulus, double radius, const std::string& kind,
                         const std::vector<std::string>& wraps) {
  std::string keyword;
  if (kind == "tendon")
    keyword = "TENDON";
  else if (kind == "ligament")
    keyword = "LIGAMENT";
  else if (kind == "pulley")
    keyword = "PULLEY";
  else
    throw Error(fmt::format("strand `{}`: kind `{}` (tendon, ligament or pulley)", name, kind));
  check_name("strand", name);
  const std::string entity = "strand " + shown(name);
  check_path(entity, path);
  for (const std::string& w : wraps)
    if (!w.empty()) check_name("", w, entity, "its wrap surface");
  if (!(rest >= 0))  // negative or NaN; 0 alone means "its start length"
    throw Error(fmt::format("{}: rest length {} mm (give a positive length, or 0 for its start "
                            "length)",
                            entity, rest));
  if (rest == 0) {
    rest = start_length(impl_->position, path);
    if (rest <= 0)
      throw Error(fmt::format("{}: no start length to rest at: {}", entity,
                              no_start_length(impl_->nodes, impl_->position, path)));
  }
  std::string line = element_line(name, keyword, path, rest, modulus, radius);
  std::vector<std::string> over;
  for (size_t s = 0; s < wraps.size(); ++s)
    if (!wraps[s].empty()) over.push_back(fmt::format("over({}, {}, 0)", wraps[s], s));
  if (!over.empty()) line += fmt::format(" wrap=({})", fmt::join(over, ", "));
  impl_->head += line + "\n";
  return *this;
}

Builder& Builder::muscle(const std::string& name, const std::string& origin,
                         const std::string& insertion, double force) {
  check_name("muscle", name);
  check_name("", origin, "muscle " + shown(name), "its origin");
  check_name("", insertion, "muscle " + shown(name), "its insertion");
  double rest = start_length(impl_->position, {origin, insertion});
  if (rest <= 0) rest = 1;  // a force source's rest length does not enter its law
  impl_->head += fmt::format("{} = MUSCLE {} {} {} mm 1 GPa 0.5 mm law=force_source({} N)\n", name,
                             origin, insertion, num(rest), num(force));
  return *this;
}

Builder& Builder::sphere(const std::string& name, const Vec3& c, double radius) {
  check_name("sphere", name);
  impl_->head += fmt::format("{} = SPHERE {} mm {} mm\n", name, vec(c), num(radius));
  return *this;
}

Builder& Builder::cylinder(const std::string& name, const Vec3& p, const Vec3& axis,
                           double radius) {
  check_name("cylinder", name);
  impl_->head +=
      fmt::format("{} = CYLINDER {} mm {} {} mm\n", name, vec(p), vec(axis), num(radius));
  return *this;
}

Builder& Builder::load(const std::string& node, const Vec3& f) {
  check_name("load on node", node);
  impl_->loads.push_back(fmt::format("  load {} {} N\n", node, vec(f)));
  return *this;
}

std::string Builder::source() const {
  std::string out = "% written by sinew::Builder\n" + impl_->head;
  if (!impl_->loads.empty())
    out += "case loaded {\n" + fmt::format("{}", fmt::join(impl_->loads, "")) + "}\n";
  return out;
}

Compilation Builder::build(const CompileOptions& options) const {
  return compile_string(source(), "<builder>", options);
}

}  // namespace sinew
