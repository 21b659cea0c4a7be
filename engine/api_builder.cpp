// sinew::Builder: a model described by calls, written as a sinew script (one statement per
// call, so a diagnostic points at the statement of the caller's entity) and compiled.
#include <fmt/format.h>

#include <cmath>

#include "engine/api_internal.hpp"

namespace sinew {

struct Builder::Impl {
  std::string head;                      ///< surfaces, nodes, elements
  std::vector<std::string> loads;        ///< `load` lines of the case `loaded`
  std::map<std::string, Vec3> position;  ///< nodes with a position, mm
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

}  // namespace

Builder::Builder() : impl_(std::make_unique<Impl>()) {}
Builder::~Builder() = default;
Builder::Builder(Builder&&) noexcept = default;
Builder& Builder::operator=(Builder&&) noexcept = default;

Builder& Builder::node(const std::string& name, const Vec3& p, const std::string& kind,
                       double radius) {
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
  return *this;
}

Builder& Builder::hinge(const std::string& name, const Vec3& p, const Vec3& axis) {
  impl_->head += fmt::format("{} = JOINT {} mm 1 mm /HINGE axis={}\n", name, vec(p), vec(axis));
  impl_->position[name] = p;
  return *this;
}

Builder& Builder::slider(const std::string& name, const Vec3& p, const Vec3& axis) {
  impl_->head += fmt::format("{} = JOINT {} mm 1 mm /SLIDER axis={}\n", name, vec(p), vec(axis));
  impl_->position[name] = p;
  return *this;
}

Builder& Builder::insertion(const std::string& name, const std::string& bone, double t) {
  impl_->head += fmt::format("{} = JOINT bone={} t={}\n", name, bone, num(t));
  return *this;
}

namespace {

/// The straight start length of `path` through nodes with positions, or 0 when a node has
/// none (an insertion): the script then states it (the compiler reports an unknown name).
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

std::string element_line(const std::string& name, const std::string& kind,
                         const std::vector<std::string>& path, double rest, double modulus,
                         double radius) {
  if (path.size() < 2)
    throw Error(fmt::format("element `{}`: a path needs two nodes or more", name));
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
  const double rest = start_length(impl_->position, {a, b});
  if (rest <= 0)
    throw Error(
        fmt::format("bone `{}`: both ends need positions (node(), hinge(), slider())", name));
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
  if (rest <= 0) rest = start_length(impl_->position, path);
  if (rest <= 0)
    throw Error(
        fmt::format("strand `{}`: give its rest length (a node of its path has no "
                    "position of its own)",
                    name));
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
  double rest = start_length(impl_->position, {origin, insertion});
  if (rest <= 0) rest = 1;  // a force source's rest length does not enter its law
  impl_->head += fmt::format("{} = MUSCLE {} {} {} mm 1 GPa 0.5 mm law=force_source({} N)\n", name,
                             origin, insertion, num(rest), num(force));
  return *this;
}

Builder& Builder::sphere(const std::string& name, const Vec3& c, double radius) {
  impl_->head += fmt::format("{} = SPHERE {} mm {} mm\n", name, vec(c), num(radius));
  return *this;
}

Builder& Builder::cylinder(const std::string& name, const Vec3& p, const Vec3& axis,
                           double radius) {
  impl_->head +=
      fmt::format("{} = CYLINDER {} mm {} {} mm\n", name, vec(p), vec(axis), num(radius));
  return *this;
}

Builder& Builder::load(const std::string& node, const Vec3& f) {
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
