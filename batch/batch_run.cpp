#include "batch/batch_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <exception>

#include "engine/parsed_pipeline.hpp"
#include "engine/pipeline.hpp"
#include "engine/session.hpp"
#include "engine/solve_report.hpp"
#include "report/csv_tables.hpp"
#include "report/engine_names.hpp"
#include "report/results.hpp"

namespace sinew::cli::batch {
namespace {

// `NAME=VALUE` as a frontend override whose span points into its own command-line buffer.
frontend::Override make_override(Session& session, const std::string& option,
                                 const std::string& name, const std::string& value) {
  support::Span span = session.add_command_line(fmt::format("{} {}={}", option, name, value));
  span.begin = static_cast<uint32_t>(option.size() + 1);
  return frontend::Override{name, value, span};
}

frontend::CompileOptions run_overrides(const Plan& plan, const RunKey& key, Session& session) {
  frontend::CompileOptions options;
  options.expansion_limit = plan.expansion_limit;
  options.memory_limit = plan.memory_limit_mib << 20;
  for (const auto& set : plan.sets) {
    size_t eq = set.find('=');
    options.sets.push_back(make_override(session, "--set", set.substr(0, eq), set.substr(eq + 1)));
  }
  for (size_t i = 0; i < plan.params.size(); ++i)
    options.sets.push_back(make_override(session, "--param", plan.params[i].name,
                                         override_text(key.params[i], plan.params[i].unit)));
  for (const auto& [name, choice] : key.variants)
    options.variants.push_back(make_override(session, "--variant", name, choice));
  return options;
}

Row failure_row(std::string case_name, std::string status, std::string message) {
  Row r;
  r.case_name = std::move(case_name);
  r.status = std::move(status);
  r.message = std::move(message);
  return r;
}

runtime::SolverOptions solver_of(const Plan& plan) {
  CommonOptions common;
  common.threshold = plan.threshold;
  common.under_relaxation = plan.under_relaxation;
  common.tolerance = plan.tolerance;
  common.max_iterations = plan.max_iterations;
  return solver_options(common, plan.solver);
}

// The cases to solve: the plan's names (an unknown one is a failure row), or every case.
std::vector<std::pair<std::string, std::optional<ir::CaseId>>> cases_of(const ir::Model& m,
                                                                        const Plan& plan) {
  std::vector<std::pair<std::string, std::optional<ir::CaseId>>> out;
  if (plan.cases.empty()) {
    for (size_t i = 0; i < m.cases.size(); ++i)
      out.emplace_back(m.cases[i].name, ir::CaseId(static_cast<int32_t>(i)));
    if (m.cases.empty()) out.emplace_back("default", std::nullopt);
    return out;
  }
  for (const auto& name : plan.cases) {
    auto it =
        std::find_if(m.cases.begin(), m.cases.end(), [&](const auto& c) { return c.name == name; });
    if (it != m.cases.end())
      out.emplace_back(name, ir::CaseId(static_cast<int32_t>(it - m.cases.begin())));
    else
      out.emplace_back(name, m.cases.empty() && name == "default"
                                 ? std::optional<ir::CaseId>()
                                 : std::optional<ir::CaseId>(ir::CaseId()));
  }
  return out;
}

Row converged_row(const runtime::CaseResult& c) {
  Row row;
  row.case_name = c.name;
  row.converged = true;
  row.residual = c.report.residual;
  row.iterations = c.report.iterations;
  row.status = "converged";
  return row;
}

// `--table NAME`: one row per entity of that tidy table (a case with none has one empty row).
void add_entity_rows(const Plan& plan, const ir::Model& m, const runtime::CaseResult& c,
                     RunOutcome& out) {
  auto rows = csv_table_rows(m, c, plan.table);
  if (rows.empty()) rows.emplace_back();
  for (auto& cells : rows) {
    Row row = converged_row(c);
    row.cells = std::move(cells);
    out.rows.push_back(std::move(row));
  }
}

void add_case_rows(const Plan& plan, const ir::Model& m, const runtime::CaseResult& c,
                   RunOutcome& out) {
  if (!plan.table.empty()) return add_entity_rows(plan, m, c, out);
  for (ir::ElementId id : reported_elements(m)) {
    const auto& r = c.elements.at(id.index());
    Row row;
    row.case_name = c.name;
    row.element = m.element(id).name;
    row.kind = std::string(ir::to_string(m.element(id).kind));
    row.tension = r.tension;
    row.slack = r.slack;
    row.converged = true;
    row.residual = c.report.residual;
    row.iterations = c.report.iterations;
    row.status = "converged";
    out.rows.push_back(std::move(row));
  }
  if (out.rows.empty() || out.rows.back().case_name != c.name) {  // a model with no elements
    Row row = failure_row(c.name, "converged", "");
    row.converged = true;
    row.residual = c.report.residual;
    row.iterations = c.report.iterations;
    out.rows.push_back(std::move(row));
  }
}

void fail(RunOutcome& out, const std::string& summary) {
  if (!out.failed) out.summary = summary;
  out.failed = true;
}

void solve_cases(const Plan& plan, const ir::Model& model, Session& session, RunCache* cache,
                 RunOutcome& out) {
  runtime::SolverOptions options = solver_of(plan);
  for (const auto& [name, which] : cases_of(model, plan)) {
    if (which && !which->valid()) {
      std::string msg = fmt::format("E0005 `{}` has no case `{}`", model.source, name);
      out.rows.push_back(failure_row(name, "no_such_case", msg));
      fail(out, "no_such_case: " + msg);
      continue;
    }
    runtime::CaseResult c =
        runtime::solve_case(model, which, options, cache ? cache->setups() : nullptr);
    c.name = name;
    if (c.report.converged()) {
      const size_t first_row = out.rows.size();
      add_case_rows(plan, model, c, out);
      // S7004 (exact tensions, undetermined positions), S7005 (stopped at the rounding floor),
      // S7010 / S7011 (a wrap ignored, a strand through a surface)
      if (!c.report.unloaded.empty() || c.report.floor > 0 || !c.surface_findings.empty()) {
        report_result(model, c, options, session.diags());
        const std::string note = first_diagnostic(session, support::Severity::warning);
        for (size_t i = first_row; i < out.rows.size(); ++i) out.rows[i].message = note;
        session.diags().clear();
      }
      continue;
    }
    size_t before = session.diags().diagnostics().size();
    report_unsolved(model, c, options, session.diags());
    std::string msg = session.diags().diagnostics().size() > before
                          ? first_diagnostic(session)
                          : std::string(status_name(c.report.status));
    Row row = failure_row(name, std::string(status_name(c.report.status)), msg);
    row.residual = c.report.residual;
    row.iterations = c.report.iterations;
    out.rows.push_back(std::move(row));
    fail(out, fmt::format("case `{}`: {}", name, msg));
    session.diags().clear();
  }
}

}  // namespace

std::string first_diagnostic(Session& session, support::Severity severity) {
  for (const auto& d : session.diags().sorted()) {
    if (d.severity != severity || d.suppressed) continue;
    std::string where;
    if (const support::Label* p = d.primary(); p && p->span.valid()) {
      const auto& file = session.sources().file(p->span.file);
      support::LineCol lc = file.line_col(p->span.begin);
      where = fmt::format("{}:{}:{}: ", file.path(), lc.line, lc.column);
    }
    return fmt::format("{} {}{}", support::code_info(d.code).code, where, d.message);
  }
  return "failed without a diagnostic";
}

namespace {

// The run's model: from the cache's parsed file when it has one, else read and parsed here.
std::optional<ir::Model> compile_run(const Plan& plan, const RunKey& key, RunCache* cache,
                                     Session& session) {
  frontend::CompileOptions options = run_overrides(plan, key, session);
  const std::string& path = plan.files.at(key.file).path;
  // The file comes after the run's override buffers, so its number is their count.
  const support::FileId id{static_cast<int32_t>(session.sources().size())};
  if (auto parsed = cache ? cache->parsed(path, id) : nullptr)
    return compile_and_verify(*parsed, options, session);
  return compile_and_verify(path, options, session);
}

}  // namespace

RunOutcome execute_run(const Plan& plan, const RunKey& key, RunCache* cache) {
  RunOutcome out;
  try {
    Session session;
    auto model = compile_run(plan, key, cache, session);
    if (!model) {
      std::string msg = first_diagnostic(session);
      out.rows.push_back(failure_row("", "compile_error", msg));
      fail(out, "compile_error: " + msg);
      return out;
    }
    session.diags().clear();  // warnings of a compile that succeeded are not the run's failure
    solve_cases(plan, *model, session, cache, out);
  } catch (const std::exception& e) {
    out.rows.assign(
        1, failure_row("", "internal_error", fmt::format("E0009 internal error: {}", e.what())));
    fail(out, out.rows.back().message);
  }
  return out;
}

}  // namespace sinew::cli::batch
