// `sinew merge OUT SHARD...`: joins the tables of a sharded batch into the one table the batch
// would have written unsharded, after checking that the shards belong together (same plan
// hash, total and format) and that every run 0..total-1 is in exactly one of them.
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "apps/sinew/batch_command.hpp"
#include "batch/batch_table.hpp"
#include "report/output.hpp"

namespace sinew::cli {
namespace {

using namespace batch;

constexpr size_t kListed = 10;  // runs named in one missing/duplicate diagnostic

std::optional<Table> load(const std::string& path, Session& s) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    s.diags().emit_global(support::Code::file_not_found, fmt::format("cannot read `{}`", path));
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  std::string why;
  auto table = read_table(text.str(), why);
  if (!table)
    s.diags().emit_global(support::Code::merge_mismatch,
                          fmt::format("`{}` is not a sinew batch table: {}", path, why));
  else if (table->torn || table->dropped)
    s.diags()
        .emit_global(support::Code::merge_missing_run,
                     fmt::format("`{}` ends in a run cut short (an interrupted write)", path))
        .help("finish that shard with `sinew batch ... --resume` and merge again");
  return table;
}

bool same_batch(const Table& a, const std::string& a_path, const Table& b,
                const std::string& b_path, Session& s) {
  std::string why;
  if (a.format != b.format)
    why = fmt::format("{} vs {}", format_name(a.format), format_name(b.format));
  else if (a.plan_hash != b.plan_hash)
    why =
        fmt::format("plan {} vs {}: {}", a.plan_hash, b.plan_hash, plan_difference(a.plan, b.plan));
  else if (a.total_runs != b.total_runs)
    why = fmt::format("{} vs {} runs", a.total_runs, b.total_runs);
  else if (a.shard.count != b.shard.count)
    why = fmt::format("{} vs {} shards", a.shard.count, b.shard.count);
  if (why.empty()) return true;
  s.diags()
      .emit_global(
          support::Code::merge_mismatch,
          fmt::format("`{}` and `{}` are not shards of one batch ({})", a_path, b_path, why))
      .note(
          "shards of one batch are written with the same files, params, variants, cases and "
          "solver, and the same --format");
  return false;
}

// Lists up to kListed runs by key, then how many more.
void list_runs(support::DiagnosticBuilder& d, const Plan& plan, const std::vector<size_t>& runs,
               const Shard& shard, const std::function<std::string(size_t)>& extra) {
  for (size_t i = 0; i < runs.size() && i < kListed; ++i)
    d.note(fmt::format("{} (shard {}/{}){}", describe(plan, run_key(plan, runs[i])),
                       runs[i] % shard.count, shard.count, extra(runs[i])));
  if (runs.size() > kListed) d.note(fmt::format("... and {} more", runs.size() - kListed));
}

// A table that a running batch has locked (batch/batch_output.cpp) is not replaced under it.
// On success `fd` holds the lock (or is -1: nothing to lock) until the caller closes it.
bool not_being_written(const std::string& path, Session& s, int& fd) {
  fd = -1;
  struct stat st {};
  if (path.empty() || path == "-" || ::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
    return true;
  fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::flock(fd, LOCK_EX | LOCK_NB) == 0) return true;
  ::close(fd);
  fd = -1;
  s.diags()
      .emit_global(support::Code::output_unwritable,
                   fmt::format("cannot write `{}`: a sinew batch is writing it", path))
      .note("the table was left as it is")
      .help("merge into another file, or wait for that batch to finish");
  return false;
}

}  // namespace

CLI::App* add_merge(CLI::App& app, MergeArgs& args) {
  CLI::App* sub = app.add_subcommand(
      "merge", "join the tables of a sharded batch, checking that no run is missing or doubled");
  sub->add_option("OUT", args.output,
                  "the merged table (written whole or not at all; - for stdout)")
      ->required();
  sub->add_option("SHARD", args.shards, "the shards' tables")->required();
  return sub;
}

int run_merge(const MergeArgs& args) {
  Session s;
  std::vector<Table> tables;
  for (const auto& path : args.shards)
    if (auto t = load(path, s)) tables.push_back(std::move(*t));
  bool ok = !s.diags().has_errors();
  for (size_t i = 1; ok && i < tables.size(); ++i)
    ok = same_batch(tables[0], args.shards[0], tables[i], args.shards[i], s);
  if (ok) {
    const Table& ref = tables[0];
    std::map<size_t, std::pair<size_t, const RunGroup*>> runs;  // run -> (table, group)
    std::vector<size_t> doubled, missing;
    std::map<size_t, std::string> doubled_where;
    for (size_t t = 0; t < tables.size(); ++t)
      for (const auto& g : tables[t].groups) {
        auto [it, fresh] = runs.try_emplace(g.run, t, &g);
        if (fresh) continue;
        doubled.push_back(g.run);
        doubled_where[g.run] =
            fmt::format(" in `{}` and `{}`", args.shards[it->second.first], args.shards[t]);
      }
    for (size_t r = 0; r < ref.total_runs; ++r)
      if (!runs.count(r)) missing.push_back(r);
    for (const auto& [r, where] : runs)
      if (r >= ref.total_runs) {
        doubled.push_back(r);
        doubled_where[r] = " beyond the batch's last run";
      }
    if (!doubled.empty()) {
      auto d =
          s.diags().emit_global(support::Code::merge_duplicate_run,
                                fmt::format("{} runs are in more than one table", doubled.size()));
      list_runs(d, ref.plan, doubled, ref.shard, [&](size_t r) { return doubled_where[r]; });
    }
    if (!missing.empty()) {
      auto d =
          s.diags().emit_global(support::Code::merge_missing_run,
                                fmt::format("{} of the batch's {} runs are in none of the tables",
                                            missing.size(), ref.total_runs));
      list_runs(d, ref.plan, missing, ref.shard, [](size_t) { return std::string(); });
      d.help("run the missing shards (or resume them) and merge again");
    }
    if (doubled.empty() && missing.empty()) {
      std::string text = header_text(ref.plan, ref.format, Shard{0, 1});
      for (const auto& [r, where] : runs) text += where.second->text;
      int lock = -1;
      if (not_being_written(args.output, s, lock)) write_output(text, args.output, s);
      if (lock >= 0) ::close(lock);
    }
  }
  s.render(CommonOptions{});
  return s.exit_code();
}

}  // namespace sinew::cli
