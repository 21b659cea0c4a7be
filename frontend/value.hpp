// Compile-time values: scalar quantities (internal units + dimension), 3-vectors of one
// dimension, booleans and strings.
#pragma once
#include <string>

#include "frontend/units.hpp"
#include "ir/model.hpp"

namespace sinew::frontend {

struct Value {
  enum class Kind { scalar, vector, boolean, string, law };
  Kind kind = Kind::scalar;
  double x = 0;    ///< scalar, internal units
  ir::Vec3 v{};    ///< vector, internal units
  Dim dim;         ///< scalar and vector
  bool b = false;  ///< boolean
  std::string s;   ///< string
  /// string: the variant it is the choice of (into Model::variants), -1 if none; kept through
  /// `let u = t`, so `u == "c"` is checked against the choices as `t == "c"` is (E0361).
  int32_t variant = -1;
  ir::Law law;  ///< law: kind and parameters; `ea` is 0 (it comes from the element)

  static Value scalar(double x, Dim d = {}) {
    Value r;
    r.x = x;
    r.dim = d;
    return r;
  }
  static Value vector(ir::Vec3 v, Dim d = {}) {
    Value r;
    r.kind = Kind::vector;
    r.v = v;
    r.dim = d;
    return r;
  }
  static Value boolean(bool b) {
    Value r;
    r.kind = Kind::boolean;
    r.b = b;
    return r;
  }
  static Value string(std::string s) {
    Value r;
    r.kind = Kind::string;
    r.s = std::move(s);
    return r;
  }
};

/// "a length", "a vector of forces", "a boolean", ... for messages.
std::string describe(const Value& v);
/// The value itself as text, in internal units: "12 mm", "(0, -1, 0) N", "true", "\"s\"".
std::string value_text(const Value& v);

}  // namespace sinew::frontend
