// Checks on a statement's arguments that do not depend on its kind: a keyword argument given
// twice, and flags on a command.
#include <cctype>

#include "frontend/lower.hpp"
#include "frontend/units.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Stmt;

// `via=A via=B`, `L=12 mm L=14 mm`, `normal=.. normal=..`: every statement looks a keyword up
// by its first occurrence, so the second used to be dropped silently. E0202 at each repeat,
// with a note at the first; the statement goes on with the first (no cascade).
bool Lowerer::check_repeated_keys(const Stmt& s) {
  bool ok = true;
  for (size_t i = 0; i < s.args.size(); ++i) {
    const syntax::Arg& a = s.args[i];
    if (a.is_flag || a.key.empty()) continue;
    for (size_t k = 0; k < i; ++k) {
      const syntax::Arg& first = s.args[k];
      if (first.is_flag || first.key != a.key) continue;
      diags_
          .emit(Code::duplicate_name, a.key_span,
                "`" + a.key + "` is given twice: `" + s.head + "` takes it once",
                "given again here")
          .note("first given here", first.key_span)
          .help("keep one `" + a.key + "=`");
      ok = false;
      break;
    }
  }
  return ok;
}

// Commands (`load`, `force`, `length`, `activation`, `mode`, `report`, `import`) take no
// flags: a flag after one used to be ignored silently. E0207 at each, like an unknown keyword
// argument (E0309), and the command is dropped.
bool Lowerer::reject_flags(const Stmt& s) {
  bool ok = true;
  for (const auto& a : s.args) {
    if (!a.is_flag) continue;
    diags_.emit(Code::unknown_flag, a.span, "unknown flag `/" + a.key + "`",
                "`" + s.head + "` takes no flags");
    ok = false;
  }
  return ok;
}

namespace {
/// The spellings find_unit() knows, for "did you mean".
const std::vector<std::string>& unit_names() {
  static const std::vector<std::string> names = {"mm",    "cm",   "m",   "N",   "kN",
                                                 "Pa",    "kPa",  "MPa", "GPa", "N/mm^2",
                                                 "N/mm2", "N/mm", "deg", "rad"};
  return names;
}
bool is_flag_word(std::string_view w) {
  std::string up(w);
  for (char& c : up) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const char* flag : {"GROUNDED", "GROUND", "FIXED", "HINGE", "SLIDER"})
    if (up == flag) return true;
  return false;
}
}  // namespace

// `TENDON P C 20 mM 1e9 0.5`: a word after a plain number that is no unit made an extra
// argument, reported as E0203 "takes 5 arguments, 6 were given" at the last one. When there
// are too many positional arguments and one is a bare name (not a value in scope) right after
// a number, the mistake is the unit: E0203 "unknown unit" at the word, with the closest unit.
bool Lowerer::check_unit_words(const Stmt& s, size_t max_positional) {
  const Positional pos(s);
  if (pos.size() <= max_positional) return true;
  for (size_t i = 1; i < pos.size(); ++i) {
    if (!pos[i - 1]->value || !pos[i]->value) continue;
    const syntax::Expr& num = *pos[i - 1]->value;
    const syntax::Expr& word = *pos[i]->value;
    if (num.kind != syntax::ExprKind::number || !num.unit.empty() ||
        word.kind != syntax::ExprKind::name || word.text.size() > 12 || find_unit(word.text) ||
        scopes_.find(word.text) || is_flag_word(word.text))
      continue;  // (a flag without its slash has its own hint, E0203)
    auto b = diags_.emit(Code::wrong_argument_count, word.span, "unknown unit `" + word.text + "`",
                         "not a unit");
    b.label(num.span, "after this number");
    if (auto close = support::closest_name(word.text, unit_names()))
      b.fix_if(word.span, word.text, *close, "did you mean `" + *close + "`?");
    b.note(
        "the units are mm, cm, m, N, kN, Pa, kPa, MPa, GPa, N/mm^2, N/mm, deg, rad; a word that "
        "is not one is read as an argument of its own");
    return false;
  }
  return true;
}

}  // namespace sinew::frontend
