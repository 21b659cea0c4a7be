// The batch table as it is written: the header first, then each run's rows appended as one
// record with one write(2) as soon as the run is flushed, so the file holds whole runs (unlike
// `run -o`, which writes whole-or-nothing: a batch must keep what it finished). A record that
// fails half-way (a file-size limit, a full disk) is cut off again, and the batch stops. With
// --resume, an existing table of the same plan, shard and format is kept and appended to.
//
// A regular output file is locked (flock) for the whole batch, so a second batch on the same
// `-o` (a requeued cluster task, two shards given one name) is refused instead of interleaving
// its rows. Devices, FIFOs and /dev/stdout are written through, unlocked (output.hpp).
#pragma once
#include <string>
#include <vector>

#include "batch/batch_params.hpp"
#include "batch/batch_plan.hpp"
#include "batch/batch_table.hpp"
#include "report/output.hpp"
#include "engine/session.hpp"
#include "report/engine_names.hpp"

namespace sinew::cli::batch {

/// What --resume found in an existing table.
struct Resumed {
  std::vector<bool> done;  ///< by run number; empty when nothing was resumed
  size_t runs = 0, failed = 0;
  size_t dropped = 0;  ///< runs cut short at the end (dropped, to be run again)
  bool has(size_t run) const { return run < done.size() && done[run]; }
};

class TableWriter {
 public:
  TableWriter(const Plan& plan, Format format, const Shard& shard)
      : plan_(plan), format_(format), shard_(shard) {}
  TableWriter(const TableWriter&) = delete;
  TableWriter& operator=(const TableWriter&) = delete;
  ~TableWriter();

  /// Opens `path` (empty or "-": stdout), locks it and writes the header, or with `resume`
  /// reads the runs already there into `resumed`. Reports E0006 / E0023 / E0005 and returns
  /// false on failure.
  bool open(const std::string& path, bool resume, Resumed& resumed, Session& session);
  /// Appends one run's rows; false (reported) when the write failed, after cutting the
  /// partial record off a regular file. Nothing is written after a failure.
  bool append(const std::string& record, Session& session);
  bool close(Session& session);
  bool to_stdout() const { return fd_ == 1; }

 private:
  bool open_regular(const std::string& path, bool resume, Resumed& resumed, Session& session);
  bool lock(Session& session);
  bool resume_from(const std::string& text, Resumed& resumed, Session& session);
  const Plan& plan_;
  Format format_;
  Shard shard_;
  std::string path_;
  int fd_ = -1;
  bool owned_ = false;    ///< fd_ is ours to close
  bool regular_ = false;  ///< a regular file: locked, and a failed record is cut off
  bool failed_ = false;
  off_t end_ = 0;  ///< bytes of whole records (regular files)
};

}  // namespace sinew::cli::batch
