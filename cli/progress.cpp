#include "cli/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace sinew::cli {

std::string progress_line(size_t done, size_t total, size_t failed, double seconds, size_t width) {
  size_t filled = total ? done * width / total : width;
  std::string bar(filled, '#');
  bar += std::string(width - filled, '.');
  std::string line = fmt::format("{}/{} runs [{}]", done, total, bar);
  if (failed) line += fmt::format(" {} failed", failed);
  if (seconds > 0 && done > 0) {
    double rate = static_cast<double>(done) / seconds;
    auto left = static_cast<long long>(static_cast<double>(total - done) / rate + 0.5);
    line += fmt::format("  {:.3g} runs/s  {}:{:02d} left", rate, left / 60, left % 60);
  }
  return line;
}

Progress::Progress(size_t total, bool enabled)
    : total_(total), active_(enabled && isatty(STDERR_FILENO)) {
  start_ = last_draw_ = std::chrono::steady_clock::now();
}

void Progress::update(size_t done, size_t failed, bool force) {
  done_ = done;
  failed_ = failed;
  if (!active_) return;
  auto now = std::chrono::steady_clock::now();
  if (!force && drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  double seconds = std::chrono::duration<double>(now - start_).count();
  std::string line = progress_line(done, total_, failed, seconds, 30);
  std::fprintf(stderr, "\r\033[K%s", line.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::clear() {
  if (!active_ || !drawn_) return;
  std::fputs("\r\033[K", stderr);
  drawn_ = false;
}

void Progress::print(const std::string& line) {
  clear();
  std::fputs(line.c_str(), stderr);
  if (active_) update(done_, failed_, true);
  std::fflush(stderr);
}

void Progress::finish() {
  clear();
  std::fflush(stderr);
}

}  // namespace sinew::cli
