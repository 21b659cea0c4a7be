#include "batch/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace sinew::cli {
namespace {

std::string clock_text(long long seconds) {
  if (seconds >= 3600)
    return fmt::format("{}:{:02d}:{:02d}", seconds / 3600, seconds / 60 % 60, seconds % 60);
  return fmt::format("{}:{:02d}", seconds / 60, seconds % 60);
}

}  // namespace

std::optional<ProgressMode> progress_mode(const std::string& name, bool stderr_is_terminal) {
  if (name == "auto") return stderr_is_terminal ? ProgressMode::bar : ProgressMode::log;
  if (name == "bar") return ProgressMode::bar;
  if (name == "log") return ProgressMode::log;
  if (name == "json") return ProgressMode::json;
  if (name == "none") return ProgressMode::none;
  return std::nullopt;
}

std::string progress_line(size_t done, size_t total, size_t failed, double seconds, size_t width) {
  std::string line = fmt::format("{}/{} runs", done, total);
  if (width) {
    size_t filled = total ? std::min(done, total) * width / total : width;
    line += fmt::format(" [{}{}]", std::string(filled, '#'), std::string(width - filled, '.'));
  }
  std::string sep = width ? "  " : ", ";
  if (failed) line += fmt::format("{}{} failed", width ? " " : ", ", failed);
  if (seconds > 0 && done > 0) {
    double rate = static_cast<double>(done) / seconds;
    auto left = static_cast<long long>(static_cast<double>(total - done) / rate + 0.5);
    line += fmt::format("{}{:.3g} runs/s{}{} left", sep, rate, sep, clock_text(left));
  }
  return line;
}

Progress::Progress(size_t total, ProgressMode mode, double interval)
    : total_(total), mode_(mode), interval_(interval) {
  start_ = last_draw_ = std::chrono::steady_clock::now();
}

std::string Progress::json_line(double seconds) const {
  double rate = seconds > 0 ? static_cast<double>(done_) / seconds : 0;
  std::string eta = rate > 0 ? fmt::format("{:.0f}", static_cast<double>(total_ - done_) / rate)
                             : std::string("null");
  return fmt::format(
      "{{\"sinew_batch_progress\":1,\"done\":{},\"total\":{},\"failed\":{},\"elapsed_s\":{:.3f},"
      "\"runs_per_s\":{:.4g},\"eta_s\":{},\"finished\":{}}}\n",
      done_, total_, failed_, seconds, rate, eta, finished_ ? "true" : "false");
}

void Progress::update(size_t done, size_t failed, bool force) {
  done_ = done;
  failed_ = failed;
  if (mode_ == ProgressMode::none) return;
  auto now = std::chrono::steady_clock::now();
  if (!force) {  // the bar at once, then at most 10 times a second; lines every interval
    if (mode_ == ProgressMode::bar && drawn_ && now - last_draw_ < std::chrono::milliseconds(100))
      return;
    // Lines: the first at once (a log shows the batch has started), then every interval.
    if (mode_ != ProgressMode::bar && drawn_ && now - last_draw_ < interval_) return;
  }
  last_draw_ = now;
  double seconds = std::chrono::duration<double>(now - start_).count();
  if (mode_ == ProgressMode::bar) {
    std::string line = progress_line(done, total_, failed, seconds, 30);
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
    drawn_ = true;
  } else if (mode_ == ProgressMode::log) {
    std::fprintf(stderr, "batch: %s\n", progress_line(done, total_, failed, seconds, 0).c_str());
    drawn_ = true;
  } else {
    std::fputs(json_line(seconds).c_str(), stderr);
    drawn_ = true;
  }
  std::fflush(stderr);
}

void Progress::clear() {
  if (mode_ != ProgressMode::bar || !drawn_) return;
  std::fputs("\r\033[K", stderr);
  drawn_ = false;
}

void Progress::print(const std::string& line) {
  clear();
  std::fputs(line.c_str(), stderr);
  if (mode_ == ProgressMode::bar) update(done_, failed_, true);
  std::fflush(stderr);
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  // The batch prints its own last line; a program watching json gets a last object too.
  if (mode_ == ProgressMode::json) update(done_, failed_, true);
  clear();
  std::fflush(stderr);
}

}  // namespace sinew::cli
