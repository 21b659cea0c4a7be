#include "grammar/names.hpp"

#include <array>
#include <cctype>

namespace sinew::grammar {
namespace {

// Kept in step with grammar/internal/rules.hpp (keywords, commands, unit_name),
// frontend/statements.cpp (kinds) and frontend/eval.cpp (constants);
// test/grammar/names_test.cpp checks that every word of rules.hpp is refused.
constexpr std::array<std::string_view, 18> kKeywords = {
    "let",    "param", "for",  "in",     "if",         "else", "variant", "submodel", "case",
    "true",   "false", "report", "mode", "force", "length", "activation", "load",   "import"};
constexpr std::array<std::string_view, 11> kUnits = {"kN",  "N",   "mm",  "cm",  "m",  "GPa",
                                                     "MPa", "kPa", "Pa",  "deg", "rad"};
constexpr std::array<std::string_view, 10> kKinds = {"joint",   "node",     "bone",   "muscle",
                                                     "tendon",  "pulley",   "ligament", "sphere",
                                                     "cylinder", "mirror"};
constexpr std::array<std::string_view, 4> kConstants = {"pi", "nan", "inf", "infinity"};

bool ident_first(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

template <size_t N>
bool in(const std::array<std::string_view, N>& words, std::string_view w) {
  for (std::string_view x : words)
    if (x == w) return true;
  return false;
}

}  // namespace

std::optional<std::string> name_problem(std::string_view name) {
  if (name.empty()) return std::string("is empty");
  bool ok = ident_first(name[0]);
  for (char c : name) ok = ok && ident_char(c) && static_cast<unsigned char>(c) < 0x80;
  if (!ok)
    return std::string(
        "is not a name (a name is an ASCII letter or `_`, then letters, digits and `_`)");
  if (in(kKeywords, name)) return std::string("is a keyword of the language");
  if (in(kUnits, name)) return std::string("is a unit");
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (in(kKinds, lower)) return std::string("is a statement kind (kinds are read in any case)");
  // As written in lower case only: the evaluator reads `PI` as pi too, but only where a value
  // is read, never an entity's name, and `PI` is the palmar interossei
  // (examples/synthesis/synthesis.py).
  if (in(kConstants, name)) return std::string("is a constant of the language");
  return std::nullopt;
}

}  // namespace sinew::grammar
