// textDocument/signatureHelp: the form of the statement the cursor is in (`NAME = KIND ...`, a
// submodel instance), with the positional argument under the cursor active.
#include <cctype>

#include "lsp/server.hpp"

namespace sinew::lsp {
namespace {

struct Form {
  const char* kinds;  ///< space-separated kind words, upper case
  const char* label;
  std::vector<const char*> params;
  const char* doc;
};

const std::vector<Form>& forms() {
  static const std::vector<Form> all = {
      {"JOINT NODE",
       "JOINT X Y Z R",
       {"X", "Y", "Z", "R"},
       "a node at (X, Y, Z) mm, radius R mm; or JOINT (x, y, z) R; JOINT bone=B t=0.3; flags "
       "/GROUNDED /HINGE /SLIDER (with axis=), contact=(S, ...)"},
      {"BONE TENDON LIGAMENT PULLEY MUSCLE",
       "KIND Ja Jb L K R",
       {"Ja", "Jb", "L", "K", "R"},
       "from Ja to Jb, rest length L mm, modulus K Pa, radius R mm; via=(V, ...), "
       "wrap=S | wrap=(over(S, segment, side), ...), law=..."},
      {"SPHERE",
       "SPHERE (x, y, z) R",
       {"(x, y, z)", "R"},
       "a fixed sphere of centre (x, y, z) mm; or SPHERE R anchor=A (centred on node A)"},
      {"CYLINDER",
       "CYLINDER (point) (axis) R",
       {"(point)", "(axis)", "R"},
       "a fixed cylinder; or CYLINDER R anchor=(A, B); CYLINDER R bone=B"},
      {"MIRROR",
       "MIRROR instance normal=(x, y, z)",
       {"instance"},
       "the instance reflected across a plane: normal=, point=, swap=(P, Q, ...)"},
  };
  return all;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// The positional arguments completed before the end of `args` (parenthesised groups are one;
// `key=value` and `/FLAG` do not count).
int active_argument(std::string_view args) {
  int count = 0, depth = 0;
  bool in_arg = false, positional = true;
  for (char c : args) {
    if (c == '(' || c == '[') ++depth;
    if (c == ')' || c == ']') --depth;
    const bool blank = (c == ' ' || c == '\t') && depth <= 0;
    if (blank && in_arg) {
      count += positional ? 1 : 0;
      in_arg = false;
    } else if (!blank && !in_arg) {
      in_arg = true;
      positional = c != '/';
    }
    if (c == '=' && depth <= 0) positional = false;
  }
  return count;
}

Json signature(const std::string& label, const std::vector<std::string>& params,
               const std::string& doc, int active) {
  Json ps = Json::array();
  for (const auto& p : params) ps.push_back({{"label", p}});
  return {
      {"signatures", Json::array({{{"label", label}, {"documentation", doc}, {"parameters", ps}}})},
      {"activeSignature", 0},
      {"activeParameter", std::min<int>(active, static_cast<int>(params.size()) - 1)}};
}

}  // namespace

Json Server::signature_help(const Json& params) {
  Analysis& a = analysis(params);
  if (!a.checked.file.valid()) return nullptr;
  std::string_view text = a.checked.session->sources().file(a.checked.file).text();
  const uint32_t at = offset(a, params);
  size_t start = at == 0 ? 0 : text.rfind('\n', at - 1);
  start = start == std::string_view::npos || at == 0 ? 0 : start + 1;
  std::string_view line = text.substr(start, at - start);
  line = line.substr(std::min(line.rfind(';') + 1, line.size()));  // `a; b` on one line
  const size_t eq = line.find('=');
  const size_t w = std::min(line.find_first_not_of(" \t"), line.size());
  const std::string_view word = line.substr(w, line.find_first_of(" \t", w) - w);
  if (eq == std::string_view::npos || word == "let" || word == "param" || word == "variant")
    return nullptr;
  size_t b = line.find_first_not_of(" \t", eq + 1), e = b;
  while (e < line.size() && (std::isalnum(static_cast<unsigned char>(line[e])) || line[e] == '_'))
    ++e;
  if (b == std::string_view::npos || e == b || e == line.size()) return nullptr;
  const std::string kind(line.substr(b, e - b));
  const int active = active_argument(line.substr(e + 1));
  for (const Form& f : forms()) {
    if ((" " + std::string(f.kinds) + " ").find(" " + upper(kind) + " ") == std::string::npos)
      continue;
    std::vector<std::string> ps(f.params.begin(), f.params.end());
    std::string label = f.label;
    if (label.compare(0, 4, "KIND") == 0) label = upper(kind) + label.substr(4);
    return signature(label, ps, f.doc, active);
  }
  for (const engine::NameDef* d : index(a).find(kind)) {  // an instance of a submodel
    if (d->kind != engine::NameKind::submodel) continue;
    std::vector<std::string> ps;
    std::string label = kind;
    for (const auto& c : d->children) {
      if (c.kind != engine::NameKind::port && c.kind != engine::NameKind::parameter) continue;
      ps.push_back(c.kind == engine::NameKind::port ? c.name : c.name + "=");
      label += " " + ps.back();
    }
    return signature(label, ps, "an instance of submodel " + kind, active);
  }
  return nullptr;
}

}  // namespace sinew::lsp
