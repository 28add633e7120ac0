// A terminal progress bar for CLI commands: silent unless stderr is a terminal and the operation
// has already taken two seconds, so short runs and piped output stay clean.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <string_view>

#include "manava/core/deadline.h"
#include "manava/core/progress.h"

namespace manava::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::string title) : title_(std::move(title)), tty_(::isatty(STDERR_FILENO) == 1) {}
  ~ProgressBar() { finish(); }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// The callback to hand to a library; valid while this bar lives.
  ProgressFn callback() {
    return [this](double fraction, std::string_view label) { update(fraction, label); };
  }

  void update(double fraction, std::string_view label) {
    if (!tty_ || clock_.elapsedMs() < 2000.0) return;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth + 0.5);
    std::string bar(static_cast<std::size_t>(std::clamp(filled, 0, kWidth)), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r%s [%s] %3d%% %-30.30s", title_.c_str(), bar.c_str(), static_cast<int>(fraction * 100),
                 std::string(label).c_str());
    std::fflush(stderr);
    shown_ = true;
  }

  void finish() {
    if (shown_) std::fprintf(stderr, "\n");
    shown_ = false;
  }

 private:
  std::string title_;
  bool tty_;
  bool shown_ = false;
  Stopwatch clock_;
};

}  // namespace manava::cli
