// Commands: `report A B ...`, `import "file"` / `import module`, and inside a case
// `mode forces|posture`, `force M F`, `length M L`, `activation M a`, `load J (fx, fy, fz)`.
#include "frontend/lower.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Stmt;

void Lowerer::command(const Stmt& s) {
  const std::string& c = s.head;
  if (c == "import") return import(s);
  if (c == "report") {
    if (current_case_ >= 0) {
      diags_.emit(Code::misplaced_statement, s.head_span, "`report` belongs at the top level",
                  "inside a case");
      return;
    }
    if (!check_args(s, 1, 1000000, {}, "report NAME NAME ...")) return;
    for (const syntax::Arg* a : positional(s)) {
      auto ref = node_ref(*a->value, "a reported element");
      if (!ref) continue;
      defer(Pending::report, *ref, -1, static_cast<int32_t>(model_.reports.size()));
      model_.reports.emplace_back();
    }
    return;
  }
  if (current_case_ < 0) {
    diags_
        .emit(Code::misplaced_statement, s.head_span, "`" + c + "` belongs inside a `case { }`",
              "outside any case")
        .help("write it inside `case NAME { ... }`");
    return;
  }
  ir::LoadCase& lc = model_.cases[static_cast<size_t>(current_case_)];
  if (c == "mode") {
    if (!check_args(s, 1, 1, {}, "mode forces | posture")) return;
    if (case_mode_span_) {  // the last `mode` used to win silently
      diags_
          .emit(Code::repeated_setting, s.head_span,
                "case `" + lc.name + "` sets its mode twice", "set again here")
          .note("first set here: a case has one mode", *case_mode_span_)
          .help("keep one `mode` line");
      return;
    }
    case_mode_span_ = s.head_span;
    const syntax::Expr& e = *positional(s)[0]->value;
    std::string m = e.kind == syntax::ExprKind::name ? e.text : "";
    if (m == "forces") {
      lc.mode = ir::ProblemMode::forces;
    } else if (m == "posture") {
      lc.mode = ir::ProblemMode::posture;
    } else {
      diags_.emit(Code::unknown_argument, e.span, "a case's mode is `forces` or `posture`",
                  "unknown mode");
    }
    return;
  }
  if (c == "load") {
    if (!check_args(s, 2, 2, {}, "load JOINT (fx, fy, fz) N")) return;
    auto pos = positional(s);
    auto ref = node_ref(*pos[0]->value, "a loaded joint");
    auto f = eval_.vector(*pos[1]->value, dims::force, "N", "a point load");
    if (!ref || !f) return;
    defer(Pending::case_load, *ref, current_case_, static_cast<int32_t>(lc.loads.size()));
    lc.loads.push_back(ir::PointLoad{ir::NodeId{}, *f});
    return;
  }
  // force / length / activation MUSCLE VALUE
  if (!check_args(s, 2, 2, {}, c + " MUSCLE VALUE")) return;
  auto pos = positional(s);
  auto ref = node_ref(*pos[0]->value, "a muscle");
  if (!ref) return;
  ir::MuscleSetting m;
  if (c == "force") {
    auto f = eval_.scalar(*pos[1]->value, dims::force, "N", "a muscle force");
    if (!f) return;
    if (*f < 0) {  // the same domain as `force_source(F)`: a muscle only pulls
      diags_.emit(Code::non_positive, pos[1]->value->span, "a muscle force must be >= 0",
                  "is negative");
      return;
    }
    m.force = *f;
  } else if (c == "length") {
    auto l = eval_.scalar(*pos[1]->value, dims::length, "mm", "a muscle rest length");
    if (!l) return;
    if (*l <= 0) {
      diags_.emit(Code::non_positive, pos[1]->value->span, "a rest length must be positive",
                  "not positive");
      return;
    }
    m.rest_length = *l;
  } else {
    auto a = eval_.scalar(*pos[1]->value, dims::none, "", "an activation");
    if (!a) return;
    if (*a < 0 || *a > 1) {
      diags_.emit(Code::non_positive, pos[1]->value->span, "an activation is between 0 and 1",
                  "out of range");
      return;
    }
    m.activation = *a;
  }
  defer(Pending::case_muscle, *ref, current_case_, static_cast<int32_t>(lc.muscles.size()));
  lc.muscles.push_back(m);
}

}  // namespace sinew::frontend
