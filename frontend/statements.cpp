// Statement elaboration: let / param, loops, conditions, and the dispatch of declarations.
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "frontend/lower.hpp"
#include "ir/heap.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Stmt;
using syntax::StmtKind;

namespace {
std::string lower_case(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool same_word(std::string_view a, std::string_view lower) {
  if (a.size() != lower.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != lower[i]) return false;
  return true;
}

/// How many joints and links the top-level declarations of `body` define.
std::pair<size_t, size_t> count_declarations(const std::vector<Stmt>& body) {
  size_t joints = 0, links = 0;
  for (const Stmt& s : body) {
    if (s.kind != StmtKind::decl) continue;
    if (same_word(s.head, "joint") || same_word(s.head, "node")) {
      ++joints;
    } else if (same_word(s.head, "tendon") || same_word(s.head, "muscle") ||
               same_word(s.head, "bone") || same_word(s.head, "ligament") ||
               same_word(s.head, "pulley")) {
      ++links;
    }
  }
  return {joints, links};
}

void collect_value_names(const std::vector<Stmt>& body,
                         std::unordered_map<std::string, support::Span>& out) {
  for (const Stmt& s : body) {
    if (s.kind == StmtKind::let || s.kind == StmtKind::param || s.kind == StmtKind::variant)
      out.emplace(s.name, s.name_span);
    if (s.kind != StmtKind::submodel) {
      collect_value_names(s.body, out);
      collect_value_names(s.else_body, out);
    }
  }
}
}  // namespace

Lowerer::Lowerer(support::SourceManager& sm, support::DiagnosticEngine& diags,
                 const CompileOptions& opt, ir::Model& model)
    : sm_(sm), diags_(diags), opt_(opt), model_(model), eval_(diags, scopes_) {
  eval_.set_usage(&model_.params, &model_.variants);
}

void Lowerer::lower_file(const syntax::File& file) {
  // Room for what the top-level declarations define, so that the IR's arrays and the name
  // tables are not regrown: each regrowth copies into fresh memory, and on a large netlist the
  // first touch of fresh memory, not the instructions, is most of the compile time.
  const auto [joints, links] = count_declarations(file.stmts);
  model_.nodes.reserve(joints);
  model_.elements.reserve(links);
  model_.provenance.reserve(joints + links);
  pending_.reserve(2 * links);
  nodes_.reserve(joints);
  elements_.reserve(links);
  file_stack_.push_back(file.file);
  imported_.insert(canonical_path(sm_.file(file.file).path()));
  lower_stmts_of(file);
  file_stack_.pop_back();
}

void Lowerer::lower_stmts_of(const syntax::File& file) {
  collect_value_names(file.stmts, all_value_names_);
  eval_.set_later_names(&all_value_names_);
  broken_names_.insert(file.broken_names.begin(), file.broken_names.end());
  eval_.set_broken_names(&broken_names_);
  stmts(file.stmts);
}

void Lowerer::stmts(const std::vector<Stmt>& body) {
  for (const Stmt& s : body) {
    if (limit_hit_) return;
    stmt(s);
  }
}

bool Lowerer::count_generated(support::Span where) {
  if (limit_hit_) return false;
  if (++generated_ <= opt_.expansion_limit) return true;
  limit_hit_ = true;
  support::Span at = loop_spans_.empty() ? where : loop_spans_.front();
  std::string loop = loop_names_.empty() ? "the model" : "loop `" + loop_names_.front() + "`";
  diags_
      .emit(Code::expansion_limit, at,
            loop + " generates more than " + std::to_string(opt_.expansion_limit) + " statements",
            "expansion stopped here")
      .note("the limit guards against runaway loops")
      .help("a model that really is this large: raise it with `--expansion-limit N` "
            "(CompileOptions::expansion_limit in the API)");
  return false;
}

size_t Lowerer::entity_bytes(size_t name_length) {
  // Calibrated against peak RSS (test/mutation/memory_test.py): the record (the mean of a
  // node's and an element's: a link is made per joint in the usual netlist) and its
  // provenance in their arrays, the name twice (the entity's and the name table's key), the
  // table's node and bucket, an element's two ends. The arrays grow by doubling but are
  // regrown one at a time, so the peak holds about one copy of each.
  constexpr size_t kRecord = (sizeof(ir::Node) + sizeof(ir::Element)) / 2;
  constexpr size_t kTableNode =
      ir::heap_chunk(2 * sizeof(void*) + sizeof(std::string) + sizeof(Defined));
  constexpr size_t kPath = ir::heap_chunk(2 * sizeof(ir::NodeId));
  return kRecord + sizeof(ir::Provenance) + 2 * ir::string_heap(name_length) + kTableNode +
         2 * sizeof(void*) + kPath;
}

bool Lowerer::charge(size_t bytes, support::Span where) {
  if (limit_hit_) return false;
  charged_ += bytes;
  if (charged_ <= opt_.memory_limit) return true;
  limit_hit_ = true;
  diags_
      .emit(Code::expansion_limit, where,
            "the model grows past " + std::to_string(opt_.memory_limit >> 20) +
                " MiB of entities here",
            "memory limit reached here")
      .note(
          "instances, loops and mirrors may build at most this much; a submodel that "
          "instantiates the next one twice doubles the model at each level")
      .help("a model that really is this large: raise it with `--memory-limit MIB` "
            "(CompileOptions::memory_limit in the API, bytes)");
  return false;
}

void Lowerer::stmt(const Stmt& s) {
  if (!count_generated(s.span)) return;
  switch (s.kind) {
    case StmtKind::let:
    case StmtKind::param:
      let_or_param(s);
      break;
    case StmtKind::for_loop:
      for_loop(s);
      break;
    case StmtKind::if_block:
      if_block(s);
      break;
    case StmtKind::decl:
      check_repeated_keys(s);
      decl(s);
      break;
    case StmtKind::variant:
      variant(s);
      break;
    case StmtKind::case_block:
      case_block(s);
      break;
    case StmtKind::command:
      check_repeated_keys(s);
      if (reject_flags(s)) command(s);
      break;
    case StmtKind::submodel:
      submodel_def(s);
      break;
  }
}

void Lowerer::let_or_param(const Stmt& s) {
  check_value_name(s.name, s.name_span);
  const bool misplaced = s.kind == StmtKind::param && !check_top_level(s, "param");
  auto v = misplaced ? std::nullopt : eval_.eval(*s.value);
  Binding b;
  b.defined_at = s.name_span;
  if (!v) {  // bound as failed, so later uses do not report it again
    b.failed = true;
    scopes_.bind(s.name, b);
    return;
  }
  b.value = *v;
  if (s.kind == StmtKind::let && opt_.let_values && scopes_.depth() == 1)
    opt_.let_values->push_back({s.name, s.name_span, value_text(*v)});
  if (s.kind == StmtKind::param) {
    if (v->kind != Value::Kind::scalar) {
      diags_.emit(Code::wrong_type, s.value->span, "a param must be a number with a unit",
                  describe(*v));
      b.failed = true;
      scopes_.bind(s.name, b);
      return;
    }
    // The unit the param is written in; a bare `--set` value is read in it.
    std::string unit = s.value->kind == syntax::ExprKind::number ? s.value->unit : "";
    if (unit.empty()) unit = internal_unit(v->dim);
    override_param(s, b.value, unit);
    ir::Param p;
    p.name = s.name;
    p.value = b.value.x;
    p.unit = unit;
    if (auto info = find_unit(unit)) p.scale = info->to_internal;
    p.prov = provenance(s.span);
    p.used = false;
    b.is_param = true;
    b.index = model_.params.size();
    model_.params.push_back(std::move(p));
  }
  if (Binding* old = scopes_.bind(s.name, b)) {
    diags_
        .emit(Code::redefinition, s.name_span, "`" + s.name + "` is already defined",
              "defined again here")
        .label(old->defined_at, "first defined here")
        .help("choose another name; names are not shadowed");
  }
}

void Lowerer::for_loop(const Stmt& s) {
  auto from = eval_.integer(*s.value, "a loop bound");
  auto to = eval_.integer(*s.to, "a loop bound");
  if (!from || !to) {  // the body's names are not made: their uses stay silent
    mark_defined_broken(s.body);
    return;
  }
  long long count = *to >= *from ? *to - *from + 1 : 0;
  // Reject an oversized loop before running it: iterations x statements per iteration.
  double estimate =
      static_cast<double>(count) * static_cast<double>(std::max<size_t>(1, s.body.size()));
  if (estimate + static_cast<double>(generated_) > static_cast<double>(opt_.expansion_limit)) {
    loop_names_.push_back(s.name);
    loop_spans_.push_back(s.span);
    generated_ = opt_.expansion_limit;
    count_generated(s.span);
    loop_names_.pop_back();
    loop_spans_.pop_back();
    return;
  }
  check_value_name(s.name, s.name_span);
  loop_names_.push_back(s.name);
  loop_spans_.push_back(s.span);
  for (long long i = *from; i <= *to && !limit_hit_; ++i) {
    scopes_.push();
    Binding b;
    b.value = Value::scalar(static_cast<double>(i));
    b.defined_at = s.name_span;
    b.used = true;
    if (Binding* old = scopes_.bind(s.name, b)) {
      diags_
          .emit(Code::redefinition, s.name_span, "loop variable `" + s.name + "` hides a name",
                "defined again here")
          .label(old->defined_at, "first defined here");
      scopes_.pop();
      break;
    }
    push_context(
        {support::Severity::note, "in loop `" + s.name + " = " + std::to_string(i) + "`", s.span});
    stmts(s.body);
    pop_context();
    scopes_.pop();
  }
  loop_names_.pop_back();
  loop_spans_.pop_back();
}

// The names `body` would define (`J` of `J[i] = ...`, a `let`), as broken (see broken()).
void Lowerer::mark_defined_broken(const std::vector<Stmt>& body) {
  for (const Stmt& s : body) {
    if (s.target) {
      const syntax::Expr* at = s.target.get();
      while ((at->kind == syntax::ExprKind::index || at->kind == syntax::ExprKind::member) &&
             !at->operands.empty())
        at = at->operands[0].get();
      if (at->kind == syntax::ExprKind::name) broken_names_.insert(prefix_ + at->text);
    }
    if (!s.name.empty() && s.kind != StmtKind::for_loop && s.kind != StmtKind::submodel)
      broken_names_.insert(s.name);
    mark_defined_broken(s.body);
    mark_defined_broken(s.else_body);
  }
}

void Lowerer::if_block(const Stmt& s) {
  auto cond = eval_.boolean(*s.value, "an `if` condition");
  if (!cond) return;
  scopes_.push();
  stmts(*cond ? s.body : s.else_body);
  scopes_.pop();
}

void Lowerer::decl(const Stmt& s) {
  if (current_case_ >= 0) {
    diags_
        .emit(Code::misplaced_statement, s.span,
              "a case sets loads; `" + s.head + "` declarations belong outside it", "inside a case")
        .help("move it above the `case`");
    return;
  }
  auto name = name_of(*s.target);
  if (!name) return;
  std::string kind = lower_case(s.head);
  if (kind == "joint" || kind == "node") return joint(s, *name);
  if (kind == "bone") return link(s, *name, ir::ElementKind::bone);
  if (kind == "muscle") return link(s, *name, ir::ElementKind::muscle);
  if (kind == "tendon") return link(s, *name, ir::ElementKind::tendon);
  if (kind == "pulley") return link(s, *name, ir::ElementKind::pulley);
  if (kind == "ligament") return link(s, *name, ir::ElementKind::ligament);
  if (kind == "sphere" || kind == "cylinder") return surface(s, *name, kind == "sphere");
  if (kind == "mirror") return mirror(s, *name);
  if (submodels_.count(s.head)) return instance(s, *name);
  std::vector<std::string> kinds = {"JOINT",  "NODE",     "BONE",   "MUSCLE",   "TENDON",
                                    "PULLEY", "LIGAMENT", "SPHERE", "CYLINDER", "MIRROR"};
  for (const auto& [sub, def] : submodels_) kinds.push_back(sub);
  auto b = diags_.emit(Code::unknown_kind, s.head_span, "unknown kind `" + s.head + "`",
                       "not a statement kind");
  std::string upper = s.head;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (auto close = support::closest_name(upper, kinds))
    b.fix_if(s.head_span, s.head, *close, "did you mean `" + *close + "`?");
}

}  // namespace sinew::frontend
