// The keyword arguments of nodes and links that name other entities or laws:
// via=(A, B), contact=S | (S1, S2), wrap=S | over(S, segment, side) | (..), law=...
#include "frontend/lower.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Expr;
using syntax::ExprKind;

namespace {
/// `x` or the elements of a tuple `(x, y, ...)`.
std::vector<const Expr*> items(const Expr& e) {
  std::vector<const Expr*> out;
  if (e.kind == ExprKind::tuple && e.unit.empty()) {
    for (const auto& o : e.operands) out.push_back(o.get());
  } else {
    out.push_back(&e);
  }
  return out;
}
}  // namespace

bool Lowerer::node_refs(const syntax::Arg& a, std::string_view what, std::vector<NameRef>& out) {
  bool ok = true;
  for (const Expr* e : items(*a.value)) {
    auto ref = node_ref(*e, what);
    if (ref) {
      out.push_back(*ref);
    } else {
      ok = false;
    }
  }
  return ok;
}

bool Lowerer::via_refs(const syntax::Arg& a, std::vector<NameRef>& path) {
  return node_refs(a, "a via point", path);
}

bool Lowerer::contact_refs(const syntax::Arg& a, std::vector<NameRef>& out) {
  return node_refs(a, "a contact surface", out);
}

void Lowerer::wrap_refs(const syntax::Arg& a, ir::Element& el, int32_t element) {
  std::optional<NameRef> last;  // the previous wrap's surface, on segment el.wraps.back()
  for (const Expr* e : items(*a.value)) {
    ir::Wrap w;
    const Expr* surface = e;
    if (e->kind == ExprKind::call && e->text == "over") {
      if (e->operands.empty() || e->operands.size() > 3) {
        diags_.emit(Code::wrong_function_arity, e->span,
                    "`over` takes (surface[, segment[, side]])", "wrong number of arguments");
        continue;
      }
      surface = e->operands[0].get();
      if (e->operands.size() > 1) {
        auto seg = eval_.integer(*e->operands[1], "a segment index");
        if (!seg) continue;
        // The path (ends and via points) is known here: segment k joins path[k] to path[k+1].
        const auto segments = static_cast<long long>(el.path.size()) - 1;
        if (*seg < 0 || *seg >= segments) {
          diags_
              .emit(Code::bad_index, e->operands[1]->span,
                    "`" + el.name + "` has no segment " + std::to_string(*seg), "out of range")
              .note("its segments are numbered 0 to " + std::to_string(segments - 1) +
                    " from its first joint, one per via point plus one");
          continue;
        }
        w.segment = static_cast<uint32_t>(*seg);
      }
      if (e->operands.size() > 2) {
        auto side = eval_.integer(*e->operands[2], "a wrap side");
        if (!side) continue;
        if (*side < -1 || *side > 1) {
          diags_.emit(Code::bad_index, e->operands[2]->span, "a wrap side is -1, 0 or +1",
                      "out of range");
          continue;
        }
        w.side = static_cast<int8_t>(*side);
      }
    }
    auto ref = node_ref(*surface, "a wrap surface");
    if (!ref) continue;
    if (last && last->key == ref->key && el.wraps.back().segment == w.segment) {
      // `wrap=(X, X)`: the second wrap of one surface right after the first adds nothing
      diags_
          .emit(Code::duplicate_name, ref->span,
                "`" + el.name + "` wraps `" + ref->key + "` twice in a row on segment " +
                    std::to_string(w.segment),
                "again here")
          .note("first wrapped here", last->span)
          .help("a strand passes a surface once between two other wraps: remove one");
      continue;
    }
    last = ref;
    defer(Pending::wrap_surface, *ref, element, static_cast<int32_t>(el.wraps.size()));
    el.wraps.push_back(w);
  }
}

bool Lowerer::apply_law(const syntax::Arg& a, ir::Element& e) {
  std::optional<Value> v;
  const Expr& x = *a.value;
  if (x.kind == ExprKind::name && !scopes_.find(x.text)) {
    Expr call;
    call.kind = ExprKind::call;
    call.span = x.span;
    call.text = x.text;
    bool known = false;
    v = eval_.eval_law_public(call, &known);
    if (!known) v = eval_.eval(x);
  } else {
    v = eval_.eval(x);
  }
  if (!v) return false;
  if (v->kind != Value::Kind::law) {
    diags_.emit(Code::wrong_type, x.span, "`law` must be a law such as `toe_linear(0.02)`",
                describe(*v));
    return false;
  }
  double ea = e.law.ea;
  e.law = v->law;
  e.law.ea = ea;
  return true;
}

const NameRef* Lowerer::port_binding(const std::string& name) const {
  if (port_frames_.empty()) return nullptr;
  auto it = port_frames_.back().find(name);
  return it == port_frames_.back().end() ? nullptr : &it->second;
}

}  // namespace sinew::frontend
