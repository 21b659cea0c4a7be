#include "frontend/units.hpp"

#include <array>
#include <numbers>
#include <utility>

namespace sinew::frontend {

std::optional<UnitInfo> find_unit(std::string_view s) {
  static const std::array<std::pair<std::string_view, UnitInfo>, 15> table{{
      {"mm", {dims::length, 1}},
      {"cm", {dims::length, 10}},
      {"m", {dims::length, 1000}},
      {"N", {dims::force, 1}},
      {"kN", {dims::force, 1000}},
      {"Pa", {dims::modulus, 1e-6}},
      {"kPa", {dims::modulus, 1e-3}},
      {"MPa", {dims::modulus, 1}},
      {"GPa", {dims::modulus, 1e3}},
      {"N/mm^2", {dims::modulus, 1}},
      {"N/mm\xC2\xB2", {dims::modulus, 1}},
      {"N/mm2", {dims::modulus, 1}},
      {"N/mm", {dims::stiffness, 1}},
      {"deg", {dims::angle, std::numbers::pi / 180.0}},
      {"rad", {dims::angle, 1}},
  }};
  for (const auto& [name, info] : table)
    if (name == s) return info;
  return std::nullopt;
}

std::string dim_name(const Dim& d) {
  if (d == dims::none) return "a plain number";
  if (d == dims::length) return "length";
  if (d == dims::force) return "force";
  if (d == dims::angle) return "angle";
  if (d == dims::modulus) return "modulus";
  if (d == dims::stiffness) return "stiffness";
  std::string out;
  auto part = [&](const char* name, int e) {
    if (e == 0) return;
    if (!out.empty()) out += " ";
    out += name;
    if (e != 1) out += "^" + std::to_string(e);
  };
  part("length", d.length);
  part("force", d.force);
  part("angle", d.angle);
  return out;
}

std::string internal_unit(const Dim& d) {
  if (d == dims::none) return "";
  if (d == dims::length) return "mm";
  if (d == dims::force) return "N";
  if (d == dims::angle) return "rad";
  if (d == dims::modulus) return "N/mm^2";
  if (d == dims::stiffness) return "N/mm";
  std::string out;
  auto part = [&](const char* name, int e) {
    if (e == 0) return;
    if (!out.empty()) out += "*";
    out += name;
    if (e != 1) out += "^" + std::to_string(e);
  };
  part("N", d.force);
  part("mm", d.length);
  part("rad", d.angle);
  return out;
}

}  // namespace sinew::frontend
