// Progress of a batch on stderr, in one of three forms:
//   bar   a one-line bar redrawn in place (a terminal);
//   log   a plain line every `interval` seconds (a log file, CI, a cluster's job log), so a
//         long batch is never silent for hours;
//   json  the same as one JSON object per line, for programs that watch the batch.
// Lines printed with print() (each failure as it happens) go above the bar.
#pragma once
#include <chrono>
#include <cstddef>
#include <optional>
#include <string>

namespace sinew::cli {

enum class ProgressMode { none, bar, log, json };

/// `auto` (a bar on a terminal, else log), `bar`, `log`, `json` or `none`; nullopt otherwise.
std::optional<ProgressMode> progress_mode(const std::string& name, bool stderr_is_terminal);

class Progress {
 public:
  /// `interval`: seconds between log/json lines (the bar redraws at most 10 times a second).
  Progress(size_t total, ProgressMode mode, double interval = 10.0);
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress() { finish(); }

  /// Redraws (or prints a line) if its interval has passed since the last time (or `force`).
  void update(size_t done, size_t failed, bool force = false);
  /// Prints `line` (ending in '\n') to stderr, above the bar.
  void print(const std::string& line);
  /// Clears the bar; json prints its last object (`"finished":true`).
  void finish();

  bool active() const { return mode_ != ProgressMode::none; }

 private:
  void clear();
  std::string json_line(double seconds) const;
  size_t total_;
  ProgressMode mode_;
  std::chrono::duration<double> interval_;
  bool drawn_ = false, finished_ = false;
  size_t done_ = 0, failed_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

/// `12/40 runs [#######.......] 3 failed  2.5 runs/s  0:11 left`, `width` the bar's cells
/// (0: no bar, `12/40 runs, 3 failed, 2.5 runs/s, 0:11 left`).
std::string progress_line(size_t done, size_t total, size_t failed, double seconds, size_t width);

}  // namespace sinew::cli
