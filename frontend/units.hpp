// Physical dimensions and units. Internal units (as in the IR): length mm, force N,
// angle rad. A dimension is a vector of integer exponents of (length, force, angle):
// modulus N/mm^2 = force^1 length^-2, stiffness N/mm = force^1 length^-1, EA (N per unit
// strain) is a force.
#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace sinew::frontend {

struct Dim {
  int length = 0;
  int force = 0;
  int angle = 0;
  friend bool operator==(const Dim&, const Dim&) = default;
  Dim operator*(const Dim& o) const {
    return {length + o.length, force + o.force, angle + o.angle};
  }
  Dim operator/(const Dim& o) const {
    return {length - o.length, force - o.force, angle - o.angle};
  }
  bool dimensionless() const { return length == 0 && force == 0 && angle == 0; }
};

namespace dims {
inline constexpr Dim none{};
inline constexpr Dim length{1, 0, 0};
inline constexpr Dim force{0, 1, 0};
inline constexpr Dim angle{0, 0, 1};
inline constexpr Dim modulus{-2, 1, 0};
inline constexpr Dim stiffness{-1, 1, 0};
}  // namespace dims

/// A unit spelling: its dimension and the factor that converts a value in it to internal units.
struct UnitInfo {
  Dim dim;
  double to_internal = 1;
};
std::optional<UnitInfo> find_unit(std::string_view spelling);

/// A readable name for a dimension: "length", "force", "modulus", "length^2 force", ...
std::string dim_name(const Dim& d);
/// The internal unit a dimension prints in: "mm", "N", "N/mm^2", "" for none.
std::string internal_unit(const Dim& d);

/// How to write a bare number `number` (its source text) read in `base_unit` with that unit, so
/// that its value stays the same: "1e9 Pa". `rescaled` gets an equal value in a larger unit of
/// the same dimension when one reads better ("1 GPa"), or stays empty.
std::string with_base_unit(std::string_view number, std::string_view base_unit,
                           std::string* rescaled = nullptr);

}  // namespace sinew::frontend
