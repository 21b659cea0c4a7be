// What may name an entity in a sinew script: the language's identifier rule (docs/language.md
// §9, `name`; grammar/internal/rules.hpp's `ident`) less the words the grammar or the
// evaluator reads as something else. For writers of scripts (engine/api_builder.cpp) that
// must refuse a name at the call rather than write a statement that means something else.
#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace sinew::grammar {

/// Why `name` cannot be written as a plain name in a script, as a phrase ("is a keyword of
/// the language"), or nullopt when it can:
/// - not an identifier: empty, or not a letter or `_` then letters, digits and `_` (ASCII);
/// - a keyword (`let`, `param`, `for`, `in`, `if`, `else`, `variant`, `submodel`, `case`,
///   `true`, `false`) or a command (`report`, `mode`, `force`, `length`, `activation`, `load`,
///   `import`);
/// - a unit (`mm`, `N`, `GPa`, ...: case-sensitive, as units are);
/// - a statement kind (`JOINT`, `BONE`, ...: in any case, as kinds are read);
/// - a constant as written (`pi`, `nan`, `inf`, `infinity`; `PI` stays a name: an entity's
///   name is never read as a value, and it is the palmar interossei).
std::optional<std::string> name_problem(std::string_view name);

}  // namespace sinew::grammar
