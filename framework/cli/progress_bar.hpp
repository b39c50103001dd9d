#pragma once
// A progress bar on stderr, drawn only when stderr is a terminal (at most
// every 100 ms), cleared when the work is done.
#include <unistd.h>

#include <chrono>
#include <cstddef>
#include <iostream>
#include <string>

namespace forcedist::cli {

class ProgressBar {
 public:
  explicit ProgressBar(size_t total) : total_(total), enabled_(isatty(STDERR_FILENO) && total > 0) {}
  /// False when stderr is not a terminal: nothing is drawn (callers may skip computing `done`).
  bool enabled() const { return enabled_; }
  void update(size_t done) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done != total_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const int width = 40, filled = static_cast<int>(width * done / total_);
    std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] "
              << 100 * done / total_ << " %" << std::flush;
    if (done == total_) std::cerr << "\r" << std::string(width + 24, ' ') << "\r" << std::flush;
  }

 private:
  size_t total_;
  bool enabled_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace forcedist::cli
