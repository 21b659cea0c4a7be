// textDocument/completion: names of the document and its imports, statement kinds, keywords,
// flags, units, functions, laws, keyword arguments and stdlib modules, chosen by what precedes
// the cursor on its line.
#include <algorithm>
#include <filesystem>
#include <set>

#include "frontend/compile.hpp"
#include "lsp/server.hpp"

namespace sinew::lsp {
namespace {

// LSP's CompletionItemKind numbers.
enum Item : int {
  kFunction = 3,
  kVariable = 6,
  kClass = 7,
  kModule = 9,
  kProperty = 10,
  kUnit = 11,
  kKeyword = 14,
  kConstant = 21,
  kStruct = 22,
  kEnumMember = 20
};

constexpr const char* kKinds[] = {"JOINT",  "NODE",     "BONE",   "MUSCLE",   "TENDON",
                                  "PULLEY", "LIGAMENT", "SPHERE", "CYLINDER", "MIRROR"};
constexpr const char* kKeywords[] = {"let",   "param",  "variant",    "for",    "in",     "if",
                                     "else",  "case",   "submodel",   "import", "report", "mode",
                                     "force", "length", "activation", "load",   "true",   "false"};
constexpr const char* kFlags[] = {"GROUNDED", "GROUND", "FIXED", "HINGE", "SLIDER"};
constexpr const char* kUnits[] = {"mm",  "cm",  "m",      "N",    "kN",  "Pa", "kPa",
                                  "MPa", "GPa", "N/mm^2", "N/mm", "deg", "rad"};
constexpr const char* kFunctions[] = {"sqrt", "abs",   "sin",   "cos",  "tan", "asin",  "acos",
                                      "atan", "atan2", "min",   "max",  "exp", "log",   "floor",
                                      "ceil", "round", "hypot", "norm", "dot", "cross", "over"};
constexpr const char* kLaws[] = {"linear",      "tension_linear", "length_actuator", "toe_linear",
                                 "exponential", "table",          "force_source",    "hill"};
constexpr const char* kArguments[] = {"axis",    "flexion", "bone", "t",    "radius",
                                      "contact", "anchor",  "via",  "wrap", "law",
                                      "normal",  "point",   "swap"};

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

class Items {
 public:
  explicit Items(std::string prefix) : prefix_(std::move(prefix)) {}
  void add(const std::string& label, int kind, const std::string& detail = {}) {
    if (label.compare(0, prefix_.size(), prefix_) != 0 || !seen_.insert(label).second) return;
    Json item = {{"label", label}, {"kind", kind}};
    if (!detail.empty()) item["detail"] = detail;
    items_.push_back(std::move(item));
  }
  template <size_t N>
  void add_all(const char* const (&words)[N], int kind, const std::string& detail) {
    for (const char* w : words) add(w, kind, detail);
  }
  Json json() { return {{"isIncomplete", false}, {"items", std::move(items_)}}; }

 private:
  std::string prefix_;
  std::set<std::string> seen_;
  Json items_ = Json::array();
};

int item_kind(engine::NameKind k) {
  switch (k) {
    case engine::NameKind::submodel:
      return kClass;
    case engine::NameKind::param:
      return kConstant;
    case engine::NameKind::variant:
      return kEnumMember;
    case engine::NameKind::instance:
    case engine::NameKind::mirror:
      return kStruct;
    default:
      return kVariable;
  }
}

void stdlib_modules(Items& items) {
  std::error_code ec;
  const std::string dir = frontend::stdlib_dir();
  if (dir.empty()) return;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.path().extension() == ".sinew")
      items.add(entry.path().stem().string(), kModule, "stdlib module");
}

// On `x = Band ...`, an instance of a submodel: its parameters as `name=` first.
void submodel_arguments(const engine::DocumentIndex& index, const std::string& before,
                        Items& items) {
  const size_t eq = before.find('=');
  if (eq == std::string::npos) return;
  size_t b = before.find_first_not_of(" \t", eq + 1), e = b;
  while (e < before.size() && ident_char(before[e])) ++e;
  if (b == std::string::npos || e == b || e == before.size()) return;
  for (const engine::NameDef* d : index.find(before.substr(b, e - b))) {
    if (d->kind != engine::NameKind::submodel) continue;
    for (const auto& c : d->children)
      if (c.kind == engine::NameKind::parameter || c.kind == engine::NameKind::port)
        items.add(c.name + "=", kProperty,
                  std::string(engine::to_string(c.kind)) + " of " + d->name);
  }
}

}  // namespace

bool builtin_function(std::string_view name) {
  return std::find(std::begin(kFunctions), std::end(kFunctions), name) != std::end(kFunctions) ||
         std::find(std::begin(kLaws), std::end(kLaws), name) != std::end(kLaws);
}

Json Server::completion(const Json& params) {
  Analysis& a = analysis(params);
  if (!a.checked.file.valid()) return Json::array();
  std::string_view text = a.checked.session->sources().file(a.checked.file).text();
  const uint32_t at = offset(a, params);
  uint32_t begin = at;
  while (begin > 0 && ident_char(text[begin - 1])) --begin;
  size_t line_start = begin == 0 ? 0 : text.rfind('\n', begin - 1);
  line_start = line_start == std::string_view::npos || begin == 0 ? 0 : line_start + 1;
  std::string before(text.substr(line_start, begin - line_start));
  while (!before.empty() && (before.back() == ' ' || before.back() == '\t')) before.pop_back();
  const bool after_space = begin > line_start && before.size() < begin - line_start;
  Items items(std::string(text.substr(begin, at - begin)));
  if (!after_space && !before.empty() && before.back() == '/') {
    items.add_all(kFlags, kKeyword, "joint flag");
    return items.json();
  }
  if (before.size() >= 6 && before.compare(before.size() - 6, 6, "import") == 0) {
    stdlib_modules(items);
    return items.json();
  }
  submodel_arguments(index(a), before, items);
  for (const engine::NameDef* d : index(a).all())
    items.add(d->name, item_kind(d->kind),
              std::string(engine::to_string(d->kind)) + (d->head.empty() ? "" : " " + d->head));
  items.add_all(kKinds, kKeyword, "statement kind");
  items.add_all(kKeywords, kKeyword, "keyword");
  items.add_all(kUnits, kUnit, "unit");
  items.add_all(kFunctions, kFunction, "function");
  items.add_all(kLaws, kFunction, "law");
  items.add_all(kArguments, kProperty, "keyword argument");
  return items.json();
}

}  // namespace sinew::lsp
