#include "test/fuzz/tree_dump.hpp"

#include <sstream>

#include "grammar/internal/fast_path.hpp"
#include "grammar/syntax.hpp"

namespace sinew::fuzz {
namespace {

void dump_span(std::ostringstream& o, support::Span s) {
  o << '[' << s.begin << ',' << s.end << ']';
}

void dump(std::ostringstream& o, const syntax::Expr* e) {
  if (!e) {
    o << "null";
    return;
  }
  o << '(' << static_cast<int>(e->kind) << ' ' << static_cast<int>(e->number_state) << ' '
    << e->number << " '" << e->text << "' '" << e->unit << "' ";
  dump_span(o, e->span);
  dump_span(o, e->unit_span);
  for (const auto& op : e->operands) dump(o, op.get());
  o << ')';
}

void dump(std::ostringstream& o, const std::vector<syntax::Stmt>& body);

void dump(std::ostringstream& o, const syntax::Stmt& s) {
  o << '{' << static_cast<int>(s.kind) << " '" << s.head << "' '" << s.name << "' ";
  dump_span(o, s.span);
  dump_span(o, s.head_span);
  dump_span(o, s.name_span);
  dump(o, s.target.get());
  for (const auto& a : s.args) {
    o << " arg '" << a.key << "' " << a.is_flag;
    dump_span(o, a.span);
    dump_span(o, a.key_span);
    dump(o, a.value.get());
  }
  dump(o, s.value.get());
  dump(o, s.to.get());
  for (const auto& c : s.choices) o << " choice " << c;
  for (const auto& it : s.items) {
    o << " item " << it.name;
    dump_span(o, it.span);
    dump(o, it.value.get());
  }
  dump(o, s.body);
  o << (s.has_else ? " else" : "");
  dump(o, s.else_body);
  dump_span(o, s.close_span);
  o << '}';
}

void dump(std::ostringstream& o, const std::vector<syntax::Stmt>& body) {
  for (const auto& s : body) dump(o, s);
}

}  // namespace

std::string parse_dump(std::string_view text, bool fast_path) {
  const bool was = grammar::fast_path_enabled();
  grammar::set_fast_path(fast_path);
  support::SourceManager sm;
  support::DiagnosticEngine diags(sm);
  syntax::File file;
  const bool ok = grammar::parse(sm.add("t.sinew", std::string(text)), sm, diags, file);
  grammar::set_fast_path(was);
  std::ostringstream o;
  o << ok << ' ' << diags.error_count() << ' ';
  dump(o, file.stmts);
  for (const auto& d : diags.diagnostics()) {
    o << "\n" << static_cast<int>(d.code) << ' ' << d.message;
    for (const auto& l : d.labels) {
      o << " label " << l.text;
      dump_span(o, l.span);
    }
    for (const auto& c : d.children) o << " child " << c.message;
  }
  return o.str();
}

std::string fast_path_mismatch(std::string_view text) {
  std::string fast = parse_dump(text, true), grammar = parse_dump(text, false);
  if (fast == grammar) return {};
  return "fast path:\n" + fast + "\ngrammar:\n" + grammar + "\n";
}

}  // namespace sinew::fuzz
