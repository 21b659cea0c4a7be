// `sinew batch`: plan the runs, pick this shard's share, skip what --resume finds done, run
// the rest on a thread pool and append each run's rows in run order as soon as the runs
// before it are done, so an interrupted batch keeps every run it wrote. The runs are
// generated from the plan as the pool needs them, so memory does not grow with their number;
// a table that cannot be written stops the batch at once (exit 2).
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <thread>

#include "apps/sinew/batch_command.hpp"
#include "apps/sinew/commands.hpp"
#include "batch/batch_output.hpp"
#include "batch/batch_pool.hpp"
#include "batch/batch_run.hpp"
#include "batch/batch_spec.hpp"
#include "batch/progress.hpp"
#include "report/csv_tables.hpp"
#include "support/render.hpp"

namespace sinew::cli {
namespace {

using namespace batch;

std::atomic<bool> g_interrupted{false};
std::atomic<bool> g_stop{false};  // interrupted, or the table cannot be written
void on_interrupt(int) {
  g_interrupted.store(true);
  g_stop.store(true);
}

// SIGINT / SIGTERM (Ctrl-C, a cluster's time limit): stop starting runs, keep what is done.
// A second signal kills as usual.
void catch_interrupts() {
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sa.sa_flags = SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

Text command_line(Session& s, const std::string& option, const std::string& value) {
  support::Span span = s.add_command_line(option + " " + value);
  span.begin = static_cast<uint32_t>(option.size() + 1);
  return {value, span};
}

bool given(const BatchArgs& a, const std::string& option) {
  return a.app && a.app->count(option) > 0;
}

// The command line and the spec file as one request; command-line scalars win over the spec's.
std::optional<Request> build_request(BatchArgs& a, Session& s) {
  Request req;
  SpecSettings spec;
  if (!a.spec.empty() && !read_spec(a.spec, s, req, spec)) return std::nullopt;
  for (const auto& f : a.files) req.files.push_back(command_line(s, "FILE", f));
  for (const auto& p : a.params) req.params.push_back(command_line(s, "--param", p));
  for (const auto& v : a.common.variants) req.variants.push_back(command_line(s, "--variant", v));
  for (const auto& v : a.common.sets) req.sets.push_back(command_line(s, "--set", v));
  for (const auto& c : a.cases) req.cases.push_back(command_line(s, "--case", c));
  if (given(a, "--sample")) req.samples = a.sample;
  if (given(a, "--seed")) req.seed = a.seed;
  if (given(a, "--solver")) req.solver = a.solver;
  if (given(a, "--threshold")) req.threshold = a.common.threshold;
  if (given(a, "--tolerance")) req.tolerance = a.common.tolerance;
  if (given(a, "--under-relaxation")) req.under_relaxation = a.common.under_relaxation;
  if (given(a, "--max-iterations")) req.max_iterations = a.common.max_iterations;
  if (given(a, "--expansion-limit")) req.expansion_limit = a.common.expansion_limit;
  if (given(a, "--memory-limit")) req.memory_limit_mib = a.common.memory_limit_mib;
  if (spec.format && !given(a, "--format")) a.format = *spec.format;
  if (spec.output && !given(a, "--output")) a.output = *spec.output;
  if (spec.shard && !given(a, "--shard")) a.shard = *spec.shard;
  if (spec.jobs && !given(a, "--jobs")) a.jobs = *spec.jobs;
  if (spec.table && !given(a, "--table")) a.table = *spec.table;
  if (req.files.empty()) {
    s.diags()
        .emit_global(support::Code::bad_option_value, "`sinew batch` needs at least one FILE")
        .help("name model files on the command line or in the spec's `files`");
    return std::nullopt;
  }
  return req;
}

// With --diagnostics-format json or sarif, failures are collected for the one document at
// the end, at most this many (the table has every one).
constexpr size_t kReportedFailures = 20;

struct Counts {
  size_t done = 0, failed = 0;
};

// Each failed run as it happens: a cluster log must not stay silent for hours.
void report_failure(const BatchArgs& a, Session& s, Progress& progress, const std::string& text,
                    size_t failed_before) {
  if (a.common.diagnostics_format == "text") {
    Session live;
    live.diags().emit_global(support::Code::batch_run_failed, text);
    support::TextOptions options;
    options.color = use_color(a.common.color);
    progress.print(
        support::render_text(live.diags().diagnostics().back(), live.sources(), options));
    return;
  }
  if (failed_before > kReportedFailures) return;
  if (failed_before == kReportedFailures) {
    s.diags()
        .emit_global(support::Code::batch_run_failed, "more runs failed")
        .note(
            "only the first 20 are reported here; the table's `status` and `message` columns have "
            "every one");
    return;
  }
  s.diags().emit_global(support::Code::batch_run_failed, text);
}

// The runs of one shard, item i being run K + i N: generated on the fly, never listed.
size_t shard_runs(const Shard& shard, size_t total) {
  return total > shard.index ? (total - shard.index - 1) / shard.count + 1 : 0;
}

std::optional<ProgressMode> progress_of(const BatchArgs& a, Session& s) {
  if (a.no_progress) return ProgressMode::none;
  auto mode = progress_mode(a.progress, isatty(STDERR_FILENO) != 0);
  if (!mode)
    s.diags()
        .emit_global(
            support::Code::bad_option_value,
            fmt::format("`--progress` expects auto, bar, log, json or none; got `{}`", a.progress))
        .help("`--progress json` prints one JSON object per line to stderr");
  return mode;
}

int dry_run(const Plan& plan, const Shard& shard) {
  std::fprintf(stderr, "batch: %zu runs planned, %zu in shard %zu/%zu (plan %s); nothing run\n",
               plan.total(), shard_runs(shard, plan.total()), shard.index, shard.count,
               plan_hash(plan).c_str());
  return kOk;
}

int execute(BatchArgs& a, const Plan& plan, Session& s) {
  std::optional<Shard> shard = Shard{};
  if (!a.shard.empty())
    shard = parse_shard(a.shard, command_line(s, "--shard", a.shard).span, s.diags());
  auto mode = progress_of(a, s);
  if (!shard || !mode) return kUsage;
  if (a.dry_run) return dry_run(plan, *shard);
  Format format = a.format == "jsonl" ? Format::jsonl : Format::csv;
  TableWriter out(plan, format, *shard);
  Resumed resumed;
  if (!out.open(a.output, a.resume, resumed, s)) return kUsage;
  const size_t items = shard_runs(*shard, plan.total());
  auto run_of = [&](size_t i) { return shard->index + i * shard->count; };
  unsigned jobs = a.jobs ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  const size_t todo = items - std::min(items, resumed.runs);
  Progress progress(todo, *mode, a.progress_interval);
  catch_interrupts();
  bool write_failed = false;
  Counts counts;
  RunCache cache;  // each file parsed once for all runs (batch/run_cache.hpp)
  // A run already in the table is an empty outcome, skipped at once by the sink.
  std::function<std::optional<RunOutcome>(size_t)> work =
      [&](size_t i) -> std::optional<RunOutcome> {
    size_t run = run_of(i);
    if (resumed.has(run)) return std::nullopt;
    return execute_run(plan, run_key(plan, run), &cache);
  };
  std::function<void(size_t, std::optional<RunOutcome> &&)> sink =
      [&](size_t i, std::optional<RunOutcome>&& o) {
        if (!o || write_failed) return;
        RunKey key = run_key(plan, run_of(i));
        if (!out.append(render_run(plan, key, o->rows, format), s)) {
          write_failed = true;  // stop at once: every later run would be lost too
          g_stop.store(true);
          return;
        }
        if (o->failed) {
          report_failure(a, s, progress,
                         fmt::format("{} failed: {}", describe(plan, key), o->summary),
                         counts.failed);
          ++counts.failed;
        }
        ++counts.done;
      };
  std::function<void(size_t)> tick = [&](size_t) { progress.update(counts.done, counts.failed); };
  run_ordered<std::optional<RunOutcome>>(items, jobs, work, sink, tick, &g_stop);
  progress.update(counts.done, counts.failed);
  progress.finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!out.close(s) || write_failed) return kUsage;
  std::string where = out.to_stdout() ? "stdout" : "`" + a.output + "`";
  std::string line = fmt::format("batch: {} of {} runs written to {}", counts.done, todo, where);
  if (counts.failed) line += fmt::format(", {} failed", counts.failed);
  if (resumed.runs) line += fmt::format("; {} already there (resumed)", resumed.runs);
  if (resumed.dropped) line += "; the table's last run was cut short, so it was run again";
  if (g_interrupted.load()) line += "; interrupted: run again with --resume to finish";
  std::fprintf(stderr, "%s\n", line.c_str());
  if (g_interrupted.load()) return 130;
  return counts.failed || resumed.failed ? kNotConverged : kOk;
}

}  // namespace

CLI::App* add_batch(CLI::App& app, BatchArgs& args) {
  CLI::App* sub = app.add_subcommand(
      "batch", "files x variants x parameter values x cases, in parallel; one tidy table");
  sub->add_option("FILE", args.files, "model files (.sinew)");
  sub->add_option("--spec", args.spec, "a JSON batch spec (docs/batch.md)");
  sub->add_option("--param", args.params,
                  "NAME=1,2,3 | NAME=10mm:20mm:5 | NAME=uniform(A,B) | NAME=normal(MEAN,SD)");
  sub->add_option("--sample", args.sample, "points drawn from the distribution params");
  sub->add_option("--seed", args.seed, "seed of the sampled values (0)");
  sub->add_option("--case", args.cases, "solve only this case (repeatable)");
  sub->add_option("--solver", args.solver, "newton (default) or relax")
      ->check(CLI::IsMember({"newton", "relax"}));
  sub->add_option("--format", args.format, "csv (default) or jsonl")
      ->check(CLI::IsMember({"csv", "jsonl"}));
  sub->add_option("--table", args.table,
                  "a row per run, case and entity of this table instead of the tensions: "
                  "elements, nodes, joints, moment_arms, joint_torques, wraps (docs/batch.md)")
      ->check(CLI::IsMember(csv_table_names()));
  sub->add_option("-o,--output", args.output, "the table (streamed run by run; default stdout)");
  sub->add_option("-j,--jobs", args.jobs, "threads (default: every core)");
  sub->add_option("--shard", args.shard, "K/N: run only the runs whose number is K modulo N");
  sub->add_flag("--resume", args.resume, "keep the runs already in -o and run only the others");
  sub->add_option("--progress", args.progress,
                  "auto (a bar on a terminal, else a line every interval), bar, log, json, none");
  sub->add_option("--progress-interval", args.progress_interval,
                  "seconds between progress lines off a terminal (10)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--no-progress", args.no_progress, "no progress at all (--progress none)");
  sub->add_flag("--dry-run", args.dry_run, "plan the batch, print its size, run nothing");
  add_common_options(*sub, args.common);
  args.app = sub;
  return sub;
}

int run_batch(BatchArgs& args) {
  Session session;
  int code = kUsage;
  if (auto request = build_request(args, session)) {
    if (auto plan = make_plan(*request, session)) {
      plan->table = args.table;
      code = execute(args, *plan, session);
    }
  }
  session.render(args.common);
  int from_diagnostics = session.exit_code();
  if (code == kUsage || from_diagnostics == kUsage) return kUsage;
  return code;
}

}  // namespace sinew::cli
