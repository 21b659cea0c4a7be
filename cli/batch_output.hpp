// The batch table as it is written: the header first, then each run's rows appended with one
// write(2) as soon as the run is flushed, so the file always holds whole runs (unlike `run -o`,
// which writes whole-or-nothing: a batch must keep what it finished). With --resume, an
// existing table of the same plan, shard and format is kept and appended to.
#pragma once
#include <set>
#include <string>

#include "cli/batch_params.hpp"
#include "cli/batch_plan.hpp"
#include "cli/batch_table.hpp"
#include "cli/session.hpp"

namespace sinew::cli::batch {

class TableWriter {
 public:
  TableWriter(const Plan& plan, Format format, const Shard& shard)
      : plan_(plan), format_(format), shard_(shard) {}
  TableWriter(const TableWriter&) = delete;
  TableWriter& operator=(const TableWriter&) = delete;
  ~TableWriter();

  /// Opens `path` (empty or "-": stdout) and writes the header, or with `resume` reads the
  /// runs already there into `done` (and how many of them failed into `done_failed`).
  /// Reports E0006 / E0023 / E0005 and returns false on failure.
  bool open(const std::string& path, bool resume, std::set<size_t>& done, size_t& done_failed,
            Session& session);
  bool append(const std::string& text, Session& session);
  bool close(Session& session);
  bool to_stdout() const { return fd_ == 1; }

 private:
  bool resume_from(const std::string& text, std::set<size_t>& done, size_t& done_failed,
                   Session& session);
  const Plan& plan_;
  Format format_;
  Shard shard_;
  std::string path_;
  int fd_ = -1;
};

}  // namespace sinew::cli::batch
