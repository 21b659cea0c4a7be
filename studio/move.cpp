#include "studio/move.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "frontend/units.hpp"

namespace sinew::studio {
namespace {

using syntax::Expr;
using syntax::ExprKind;
using syntax::Stmt;
using syntax::StmtKind;

constexpr const char* kAxis[] = {"x", "y", "z"};

// The statement whose span starts at `at` (a node's provenance span), top-level or inside an
// `if` / `case` block; submodel and loop bodies make nodes with frames, refused before this.
const Stmt* find_stmt(const std::vector<Stmt>& stmts, const support::Span& at) {
  for (const Stmt& s : stmts) {
    if (s.span.begin == at.begin && s.span.file == at.file) return &s;
    if (s.kind == StmtKind::if_block || s.kind == StmtKind::case_block) {
      if (const Stmt* in = find_stmt(s.body, at)) return in;
      if (const Stmt* in = find_stmt(s.else_body, at)) return in;
    }
  }
  return nullptr;
}

const Stmt* find_param(const syntax::File& file, const std::string& name) {
  for (const Stmt& s : file.stmts)
    if (s.kind == StmtKind::param && s.name == name) return &s;
  return nullptr;
}

double unit_factor(const std::string& unit) {
  if (unit.empty()) return 1;
  auto u = frontend::find_unit(unit);
  return u ? u->to_internal : 1;
}

// The number a literal expression writes (`12.5`, `-3 mm`) and the bytes of its digits (the
// sign included, the unit not): nullopt when `e` is not a plain number.
struct Literal {
  const Expr* number;
  support::Span digits;
  bool negated;
};

std::optional<Literal> literal_of(const Expr& e) {
  if (e.kind == ExprKind::number && e.number_state == syntax::NumberState::ok) {
    support::Span s = e.span;
    s.end = s.begin + static_cast<uint32_t>(e.text.size());
    return Literal{&e, s, false};
  }
  if (e.kind == ExprKind::unary && e.text == "-" && e.operands.size() == 1) {
    auto inner = literal_of(*e.operands[0]);
    if (!inner || inner->negated) return std::nullopt;
    inner->digits.begin = e.span.begin;
    inner->negated = true;
    return inner;
  }
  return std::nullopt;
}

// Places after the point that keep 0.001 mm in a literal whose unit is `factor` mm.
int decimals_for(double factor) {
  return std::max(0, 3 + static_cast<int>(std::lround(std::log10(std::max(factor, 1e-9)))));
}

// The edit that makes coordinate `axis` (written as `e`, under the unit `outer` of its
// tuple) `mm`, or the reason it cannot be rewritten.
std::optional<TextEdit> coordinate_edit(const syntax::File& file, const Expr& e,
                                        const std::string& outer, double mm, int axis,
                                        std::string& why) {
  const Expr* written = &e;
  std::string param;
  if (e.kind == ExprKind::name) {
    const Stmt* p = find_param(file, e.text);
    if (!p || !p->value) {
      why = std::string("its ") + kAxis[axis] + " is `" + e.text +
            "`, not a top-level param: a computed value";
      return std::nullopt;
    }
    written = p->value.get();
    param = e.text;
  }
  auto lit = literal_of(*written);
  if (!lit) {
    why = std::string("its ") + kAxis[axis] + " is computed" +
          (param.empty() ? "" : " (the default of param `" + param + "` is an expression)");
    return std::nullopt;
  }
  const double factor = unit_factor(lit->number->unit) * unit_factor(outer);
  return TextEdit{lit->digits, format_literal(mm / factor, decimals_for(factor)), param};
}

// The expressions that write the node's x, y, z and the unit they are under (the tuple's),
// or the reason there are none.
struct Coordinates {
  const Expr* axes[3] = {};
  std::string outer;
};

std::optional<Coordinates> coordinates_of(const Stmt& s, std::string& why) {
  std::vector<const syntax::Arg*> pos;
  for (const auto& a : s.args) {
    if (a.key == "bone" && !a.is_flag) {
      why = "it is an insertion on a bone (`bone=`): its position is `t` along the bone";
      return std::nullopt;
    }
    if (!a.is_flag && a.key.empty()) pos.push_back(&a);
  }
  Coordinates c;
  if (pos.size() == 4) {
    for (int i = 0; i < 3; ++i) c.axes[i] = pos[i]->value.get();
    return c;
  }
  const Expr* p = pos.empty() ? nullptr : pos[0]->value.get();
  if (p && p->kind == ExprKind::tuple && p->operands.size() == 3) {
    for (int i = 0; i < 3; ++i) c.axes[i] = p->operands[i].get();
    c.outer = p->unit;
    return c;
  }
  why = "its position is computed (not a `(x, y, z)` of numbers or params)";
  return std::nullopt;
}

MovePlan refuse(const std::string& node, const std::string& why) {
  return MovePlan{{}, "`" + node + "` cannot be moved in the text: " + why};
}

}  // namespace

std::string format_literal(double value, int decimals) {
  // Sized to the text: 1e300 has 301 digits before the point (a fixed buffer cut it short).
  const int n = std::snprintf(nullptr, 0, "%.*f", decimals, value);
  if (n <= 0) return "0";
  std::string s(static_cast<size_t>(n) + 1, '\0');
  std::snprintf(s.data(), s.size(), "%.*f", decimals, value);
  s.resize(static_cast<size_t>(n));
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

MovePlan plan_move(const syntax::File& file, const ir::Model& model, const std::string& node,
                   const ir::Vec3& to) {
  auto it = std::find_if(model.nodes.begin(), model.nodes.end(),
                         [&](const ir::Node& n) { return n.name == node; });
  if (it == model.nodes.end()) return refuse(node, "the model has no such node");
  const ir::Provenance& prov = model.provenance.at(static_cast<size_t>(it->prov.value));
  if (!prov.frames.empty()) {
    std::string chain;
    for (const ir::Frame& f : prov.frames) chain += (chain.empty() ? "" : ", ") + f.what;
    return refuse(node, "it is made " + chain + ", not by a statement of its own");
  }
  const Stmt* s = prov.span.file == file.file ? find_stmt(file.stmts, prov.span) : nullptr;
  if (!s) return refuse(node, "its statement is not in this file");
  std::string why;
  auto coords = coordinates_of(*s, why);
  if (!coords) return refuse(node, why);
  MovePlan plan;
  std::map<std::string, std::string> params;  // a param named twice must get one value
  for (int i = 0; i < 3; ++i) {
    if (std::abs(to[i] - it->position[i]) <= 1e-6) continue;
    auto edit = coordinate_edit(file, *coords->axes[i], coords->outer, to[i], i, why);
    if (!edit) return refuse(node, why);
    if (!edit->param.empty()) {
      auto [at, fresh] = params.emplace(edit->param, edit->replacement);
      if (!fresh && at->second != edit->replacement)
        return refuse(node, "two of its coordinates are param `" + edit->param + "`");
      if (!fresh) continue;
    }
    plan.edits.push_back(std::move(*edit));
  }
  return plan;
}

}  // namespace sinew::studio
