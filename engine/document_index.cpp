#include "engine/document_index.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "engine/name_uses.hpp"
#include "grammar/syntax.hpp"

namespace sinew::engine {
namespace {

using syntax::Stmt;
using syntax::StmtKind;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The identifier a target defines: `J` of `J[i]`, `band` of `band[i].A`.
const syntax::Expr* base_name(const syntax::Expr* e) {
  while (e && (e->kind == syntax::ExprKind::index || e->kind == syntax::ExprKind::member))
    e = e->operands.empty() ? nullptr : e->operands[0].get();
  return e && e->kind == syntax::ExprKind::name ? e : nullptr;
}

NameKind decl_kind(const std::string& head) {
  const std::string k = lower(head);
  if (k == "joint" || k == "node") return NameKind::node;
  if (k == "bone" || k == "muscle" || k == "tendon" || k == "pulley" || k == "ligament")
    return NameKind::element;
  if (k == "sphere" || k == "cylinder") return NameKind::surface;
  if (k == "mirror") return NameKind::mirror;
  return NameKind::instance;
}

std::string_view text_of(const support::SourceManager& sm, support::Span s) {
  std::string_view t = sm.file(s.file).text();
  if (s.begin > t.size()) return {};
  return t.substr(s.begin, std::min<size_t>(s.end, t.size()) - s.begin);
}

class Collector {
 public:
  explicit Collector(const support::SourceManager& sm) : sm_(sm) {}

  void stmts(const std::vector<Stmt>& body, std::vector<NameDef>& out) {
    for (const auto& s : body) stmt(s, out);
  }

 private:
  NameDef named(const Stmt& s, NameKind kind) {
    NameDef d;
    d.name = d.written = s.name;
    d.kind = kind;
    d.name_span = s.name_span;
    d.stmt_span = d.full_span = s.span;
    if (s.close_span.valid()) d.full_span.end = s.close_span.end;
    return d;
  }

  void decl(const Stmt& s, std::vector<NameDef>& out) {
    const syntax::Expr* base = base_name(s.target.get());
    if (!base) return;
    NameDef d;
    d.name = base->text;
    d.written = std::string(text_of(sm_, s.target->span));
    d.kind = decl_kind(s.head);
    d.head = s.head;
    d.name_span = base->span;
    d.stmt_span = d.full_span = s.span;
    out.push_back(std::move(d));
  }

  void submodel(const Stmt& s, std::vector<NameDef>& out) {
    NameDef d = named(s, NameKind::submodel);
    for (const auto& item : s.items) {
      NameDef p;
      p.name = p.written = item.name;
      p.kind = item.value ? NameKind::parameter : NameKind::port;
      p.stmt_span = p.full_span = item.span;  // `L = 10 mm`: the name is its start
      p.name_span = {item.span.file, item.span.begin,
                     item.span.begin + static_cast<uint32_t>(item.name.size())};
      d.children.push_back(std::move(p));
    }
    stmts(s.body, d.children);
    out.push_back(std::move(d));
  }

  void stmt(const Stmt& s, std::vector<NameDef>& out) {
    switch (s.kind) {
      case StmtKind::decl:
        return decl(s, out);
      case StmtKind::let:
        return out.push_back(named(s, NameKind::let));
      case StmtKind::param:
        return out.push_back(named(s, NameKind::param));
      case StmtKind::variant:
        return out.push_back(named(s, NameKind::variant));
      case StmtKind::for_loop: {
        NameDef d = named(s, NameKind::loop_variable);
        stmts(s.body, d.children);
        return out.push_back(std::move(d));
      }
      case StmtKind::case_block: {
        NameDef d = named(s, NameKind::case_block);
        stmts(s.body, d.children);
        return out.push_back(std::move(d));
      }
      case StmtKind::if_block:  // both branches' names, in the enclosing list
        stmts(s.body, out);
        return stmts(s.else_body, out);
      case StmtKind::submodel:
        return submodel(s, out);
      case StmtKind::command:
        return;
    }
  }

  const support::SourceManager& sm_;
};

void flatten(const std::vector<NameDef>& defs, std::vector<const NameDef*>& out) {
  for (const auto& d : defs) {
    out.push_back(&d);
    flatten(d.children, out);
  }
}

bool ident_first(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

bool is_flag_word(std::string_view w) {
  std::string u = lower(std::string(w));
  return u == "grounded" || u == "ground" || u == "fixed" || u == "hinge" || u == "slider";
}

// Calls f(begin, end) for each identifier of `text` outside comments, strings, numbers' units
// and flags.
template <class F>
void scan_identifiers(std::string_view text, F&& f) {
  size_t i = 0;
  while (i < text.size()) {
    char c = text[i];
    if (c == '%') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '"') {
      for (++i; i < text.size() && text[i] != '"' && text[i] != '\n'; ++i)
        if (text[i] == '\\') ++i;
      ++i;
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      while (i < text.size() &&
             (ident_char(text[i]) || text[i] == '.' ||
              ((text[i] == '+' || text[i] == '-') && (text[i - 1] == 'e' || text[i - 1] == 'E'))))
        ++i;
    } else if (ident_first(c)) {
      size_t b = i;
      while (i < text.size() && ident_char(text[i])) ++i;
      bool flag = b > 0 && text[b - 1] == '/' && is_flag_word(text.substr(b, i - b));
      if (!flag) f(static_cast<uint32_t>(b), static_cast<uint32_t>(i));
    } else {
      ++i;
    }
  }
}

}  // namespace

std::string_view to_string(NameKind k) {
  switch (k) {
    case NameKind::node:
      return "node";
    case NameKind::element:
      return "element";
    case NameKind::surface:
      return "surface";
    case NameKind::let:
      return "let";
    case NameKind::param:
      return "param";
    case NameKind::variant:
      return "variant";
    case NameKind::submodel:
      return "submodel";
    case NameKind::port:
      return "port";
    case NameKind::parameter:
      return "submodel parameter";
    case NameKind::instance:
      return "instance";
    case NameKind::mirror:
      return "mirror";
    case NameKind::case_block:
      return "case";
    case NameKind::loop_variable:
      return "loop variable";
  }
  return "name";
}

DocumentIndex::DocumentIndex(CheckedDocument& checked, const frontend::CompileOptions& options)
    : checked_(checked) {
  if (!checked.file.valid()) return;
  index_file(checked.file, options);
  std::vector<IndexedTree> trees;
  for (size_t i = 0; i < files_.size(); ++i) trees.push_back({trees_[i].get(), &files_[i].defs});
  uses_ = resolve_uses(trees);
}

DocumentIndex::~DocumentIndex() = default;

void DocumentIndex::index_file(support::FileId file, const frontend::CompileOptions& options) {
  for (const auto& f : files_)
    if (f.file == file) return;
  support::SourceManager& sm = checked_.session->sources();
  support::DiagnosticEngine scratch(sm);  // the check reported them already
  auto owned = std::make_unique<syntax::File>();
  syntax::File& tree = *owned;
  grammar::parse(file, sm, scratch, tree);
  IndexedFile out;
  out.file = file;
  Collector(sm).stmts(tree.stmts, out.defs);
  const std::string importing = sm.file(file).path();
  for (const auto& s : tree.stmts) {
    if (s.kind != StmtKind::command || s.head != "import" || s.args.size() != 1) continue;
    const syntax::Expr* what = s.args[0].value.get();
    if (!what || (what->kind != syntax::ExprKind::string && what->kind != syntax::ExprKind::name))
      continue;
    const bool quoted = what->kind == syntax::ExprKind::string;
    if (auto p = frontend::resolve_import(quoted, what->text, importing, options))
      out.imports.push_back(*p);
  }
  std::vector<std::string> imports = out.imports;
  files_.push_back(std::move(out));
  trees_.push_back(std::move(owned));
  for (const auto& path : imports) {
    support::LoadError error = support::LoadError::none;
    support::FileId f = sm.load(path, &error);
    if (error == support::LoadError::none && f.valid()) index_file(f, options);
  }
}

std::vector<const NameDef*> DocumentIndex::all() const {
  std::vector<const NameDef*> out;
  for (const auto& f : files_) flatten(f.defs, out);
  return out;
}

std::vector<const NameDef*> DocumentIndex::find(std::string_view name) const {
  std::vector<const NameDef*> out;
  for (const NameDef* d : all())
    if (d->name == name) out.push_back(d);
  return out;
}

std::vector<support::Span> DocumentIndex::occurrences(std::string_view name) const {
  std::vector<support::Span> out;
  const support::SourceManager& sm = checked_.session->sources();
  for (const auto& f : files_) {
    std::string_view text = sm.file(f.file).text();
    scan_identifiers(text, [&](uint32_t b, uint32_t e) {
      if (text.substr(b, e - b) == name) out.push_back({f.file, b, e});
    });
  }
  return out;
}

std::vector<const NameDef*> DocumentIndex::defs_at(support::FileId file, uint32_t offset) const {
  auto within = [&](support::Span s) {
    return s.file == file && s.begin <= offset && offset <= s.end;
  };
  std::vector<const NameDef*> out;
  for (const NameDef* d : all())
    if (within(d->name_span)) out.push_back(d);
  if (!out.empty()) return out;
  for (const NameUse& u : uses_)
    if (within(u.span)) out.push_back(u.def);
  return out;
}

std::vector<support::Span> DocumentIndex::references(const NameDef& def) const {
  // A use that may name several definitions (`radial` made in both branches of an `if`)
  // joins them: renaming one must rename the others, or the branch not taken keeps the name.
  std::set<const NameDef*> defs{&def};
  std::set<std::pair<int32_t, uint32_t>> spans;
  for (size_t before = 0; before != defs.size();) {
    before = defs.size();
    for (const NameUse& u : uses_)
      if (defs.count(u.def)) spans.insert({u.span.file.value, u.span.begin});
    for (const NameUse& u : uses_)
      if (spans.count({u.span.file.value, u.span.begin})) defs.insert(u.def);
  }
  std::vector<support::Span> out;
  for (const NameDef* d : defs) out.push_back(d->name_span);
  for (const NameUse& u : uses_)
    if (defs.count(u.def)) out.push_back(u.span);
  std::sort(out.begin(), out.end(), [](const support::Span& a, const support::Span& b) {
    return std::pair(a.file.value, a.begin) < std::pair(b.file.value, b.begin);
  });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const support::Span& a, const support::Span& b) {
                          return a.file == b.file && a.begin == b.begin;
                        }),
            out.end());
  return out;
}

std::optional<std::pair<uint32_t, uint32_t>> identifier_at(std::string_view text, uint32_t offset) {
  if (offset > text.size()) return std::nullopt;
  uint32_t b = offset, e = offset;
  while (b > 0 && ident_char(text[b - 1])) --b;
  while (e < text.size() && ident_char(text[e])) ++e;
  if (b == e || !ident_first(text[b])) return std::nullopt;  // `12mm` is a number
  size_t line = b == 0 ? std::string_view::npos : text.rfind('\n', b - 1);
  line = line == std::string_view::npos ? 0 : line + 1;
  std::optional<std::pair<uint32_t, uint32_t>> found;  // only what the scan calls a name
  std::string_view rest = text.substr(line);
  scan_identifiers(rest.substr(0, std::min(rest.find('\n'), rest.size())),
                   [&](uint32_t tb, uint32_t te) {
                     if (tb + line == b) found = {b, static_cast<uint32_t>(te + line)};
                   });
  return found;
}

std::string written_name_at(std::string_view text, uint32_t begin, uint32_t end) {
  auto digits = [&](size_t from, size_t to) {
    if (from >= to) return false;
    for (size_t k = from; k < to; ++k)
      if (!std::isdigit(static_cast<unsigned char>(text[k]))) return false;
    return true;
  };
  for (;;) {  // suffixes: `[3]`, `.M`
    if (end < text.size() && text[end] == '[') {
      size_t close = text.find(']', end);
      if (close == std::string_view::npos || !digits(end + 1, close)) break;
      end = static_cast<uint32_t>(close + 1);
    } else if (end + 1 < text.size() && text[end] == '.' && ident_first(text[end + 1])) {
      end += 2;
      while (end < text.size() && ident_char(text[end])) ++end;
    } else {
      break;
    }
  }
  for (;;) {  // prefixes this is a member of: `radial.`, `band[2].`
    if (begin < 2 || text[begin - 1] != '.') break;
    uint32_t b = begin - 1;
    if (text[b - 1] == ']') {
      size_t open = text.rfind('[', b - 1);
      if (open == std::string_view::npos || !digits(open + 1, b - 1)) break;
      b = static_cast<uint32_t>(open);
    }
    uint32_t s = b;
    while (s > 0 && ident_char(text[s - 1])) --s;
    if (s == b || !ident_first(text[s])) break;
    begin = s;
  }
  return std::string(text.substr(begin, end - begin));
}

}  // namespace sinew::engine
