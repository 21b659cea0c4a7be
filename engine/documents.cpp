#include "engine/documents.hpp"

#include <exception>
#include <filesystem>
#include <new>

#include "engine/lint_config.hpp"
#include "engine/pipeline.hpp"
#include "lint/lint.hpp"

namespace sinew::engine {
namespace fs = std::filesystem;

std::string DocumentStore::key(const std::string& path) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::path(path), ec);
  return ec ? fs::path(path).lexically_normal().string() : c.string();
}

void DocumentStore::open(const std::string& path, std::string text, int64_t version) {
  std::string k = key(path);
  docs_[k] = Document{k, std::move(text), version};
}

bool DocumentStore::change(const std::string& path, std::string text, int64_t version) {
  auto it = docs_.find(key(path));
  if (it == docs_.end()) return false;
  it->second.text = std::move(text);
  it->second.version = version;
  return true;
}

bool DocumentStore::close(const std::string& path) { return docs_.erase(key(path)) > 0; }

const Document* DocumentStore::find(const std::string& path) const {
  auto it = docs_.find(key(path));
  return it == docs_.end() ? nullptr : &it->second;
}

namespace {

// check.cpp's check_one: compile + verify, then lint.
void check(CheckedDocument& out, const std::string& path, const frontend::CompileOptions& given,
           const Overrides& overrides) {
  Session& session = *out.session;
  frontend::CompileOptions options = given;
  options.let_values = &out.let_values;
  // One at a time: a malformed text (E0005) is left out, the others still apply.
  for (const auto& s : overrides.sets) {
    CommonOptions one;
    one.sets = {s};
    if (auto parsed = compile_options(one, session)) options.sets.push_back(parsed->sets[0]);
  }
  for (const auto& v : overrides.variants) {
    CommonOptions one;
    one.variants = {v};
    if (auto parsed = compile_options(one, session))
      options.variants.push_back(parsed->variants[0]);
  }
  LintConfigs configs;
  session.diags().set_policy(configs.policy_for(path, {}, session.sources(), session.diags()));
  if (auto id = session.sources().find(path)) {
    out.file = *id;
    out.model = compile_and_verify(*id, options, session);
  } else {
    out.model = compile_and_verify(path, options, session);
    if (auto loaded = session.sources().find(path)) out.file = *loaded;
  }
  if (out.model) lint::run(*out.model, session.diags(), lint_options(options));
}

}  // namespace

CheckedDocument check_document(const DocumentStore& store, const std::string& path,
                               const frontend::CompileOptions& options,
                               const Overrides& overrides) {
  CheckedDocument out;
  out.session = std::make_unique<Session>();
  // Open buffers first: SourceManager::load returns a path already held, so the frontend's
  // imports (canonical paths) read the editor's text rather than the disk's.
  for (const auto& [k, doc] : store.documents()) out.session->sources().add(k, doc.text);
  const std::string k = DocumentStore::key(path);
  std::string what;
  try {
    check(out, k, options, overrides);
  } catch (const std::bad_alloc&) {
    what = "out of memory";
  } catch (const std::exception& e) {
    what = e.what();
  }
  if (!what.empty()) {
    out.model.reset();
    out.session->diags().emit_global(support::Code::internal_error,
                                     "internal error while checking `" + k + "`: " + what);
  }
  for (auto& d : out.session->diags().sorted())
    if (!d.suppressed) out.diagnostics.push_back(std::move(d));
  return out;
}

size_t solve_document(CheckedDocument& doc, const runtime::SolverOptions& options) {
  if (!doc.model) return 0;
  for (const auto& d : doc.diagnostics)
    if (d.severity == support::Severity::error) return 0;
  support::DiagnosticEngine& diags = doc.session->diags();
  const size_t before = diags.diagnostics().size();
  size_t solved = 0;
  try {
    doc.solved.clear();
    if (doc.model->cases.empty())
      doc.solved.push_back(solve_and_report(*doc.model, std::nullopt, options, diags));
    for (size_t c = 0; c < doc.model->cases.size(); ++c)
      doc.solved.push_back(
          solve_and_report(*doc.model, ir::CaseId(static_cast<int32_t>(c)), options, diags));
    solved = doc.solved.size();
  } catch (const std::exception& e) {
    diags.emit_global(support::Code::internal_error,
                      std::string("internal error while solving: ") + e.what());
  }
  if (diags.diagnostics().size() == before) return solved;
  doc.diagnostics.clear();
  for (auto& d : diags.sorted())
    if (!d.suppressed) doc.diagnostics.push_back(std::move(d));
  return solved;
}

}  // namespace sinew::engine
