// A one-line progress bar on stderr (count, failures, rate, time left), drawn only when
// stderr is a terminal; otherwise every call does nothing, so logs stay clean.
#pragma once
#include <chrono>
#include <cstddef>
#include <string>

namespace sinew::cli {

class Progress {
 public:
  /// `enabled` false (or stderr not a terminal) makes it silent.
  Progress(size_t total, bool enabled);
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress() { finish(); }

  /// Redraws if at least 100 ms passed since the last draw (or `force`).
  void update(size_t done, size_t failed, bool force = false);
  /// Prints `line` (ending in '\n') above the bar.
  void print(const std::string& line);
  /// Clears the bar.
  void finish();

  bool active() const { return active_; }

 private:
  void clear();
  size_t total_;
  bool active_;
  bool drawn_ = false;
  size_t done_ = 0, failed_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

/// `12/40 runs [#######.......] 3 failed  2.5 runs/s  0:11 left`, `width` the bar's cells.
std::string progress_line(size_t done, size_t total, size_t failed, double seconds, size_t width);

}  // namespace sinew::cli
