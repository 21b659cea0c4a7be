#include "frontend/units.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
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

std::string with_base_unit(std::string_view number, std::string_view base_unit,
                           std::string* rescaled) {
  std::string out = std::string(number) + " " + std::string(base_unit);
  if (!rescaled) return out;
  rescaled->clear();
  auto base = find_unit(base_unit);
  double x = 0;
  const char* first = number.data() + (!number.empty() && number[0] == '+');
  auto [end, ec] = std::from_chars(first, number.data() + number.size(), x);
  if (!base || ec != std::errc() || end != number.data() + number.size()) return out;
  // A modulus in the largest unit in which the value is at least 1 (1e9 Pa -> 1 GPa).
  static constexpr std::string_view kLarger[] = {"GPa", "MPa", "kPa"};
  for (std::string_view name : kLarger) {
    auto u = find_unit(name);
    if (!u || u->dim != base->dim || u->to_internal <= base->to_internal) continue;
    const double scale = u->to_internal / base->to_internal;
    if (std::abs(x) < scale) continue;
    std::string text = fmt::format("{}", x / scale);
    double back = 0;
    std::from_chars(text.data(), text.data() + text.size(), back);
    if (back * scale == x) *rescaled = text + " " + std::string(name);  // exactly the same value
    break;
  }
  return out;
}

}  // namespace sinew::frontend
