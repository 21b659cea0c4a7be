// The statements beyond the legacy netlist: variants, cases, commands, submodels, mirrors,
// surfaces.
#include "frontend/lower.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Stmt;

namespace {
void unsupported(support::DiagnosticEngine& d, const Stmt& s, const std::string& what) {
  d.emit(Code::unsupported, s.span, what + " is not supported yet", "not compiled");
}
}  // namespace

void Lowerer::variant(const Stmt& s) { unsupported(diags_, s, "`variant`"); }
void Lowerer::case_block(const Stmt& s) { unsupported(diags_, s, "`case`"); }
void Lowerer::command(const Stmt& s) { unsupported(diags_, s, "`" + s.head + "`"); }
void Lowerer::submodel_def(const Stmt& s) { unsupported(diags_, s, "`submodel`"); }
void Lowerer::instance(const Stmt& s, const NameRef&) { unsupported(diags_, s, "an instance"); }
void Lowerer::mirror(const Stmt& s, const NameRef&) { unsupported(diags_, s, "`MIRROR`"); }
void Lowerer::surface(const Stmt& s, const NameRef&, bool) { unsupported(diags_, s, "a surface"); }

}  // namespace sinew::frontend
