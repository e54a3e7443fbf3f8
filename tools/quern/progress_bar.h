// A one-line progress bar on stderr: simulated time, percentage, wall time left.
#pragma once

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <string>

namespace quern::cli {

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled)
      : enabled_(enabled), tty_(isatty(fileno(stderr))), start_(Clock::now()) {}

  void update(double t_s, double duration_s) {
    if (!enabled_) return;
    const double fraction = duration_s > 0 ? t_s / duration_s : 1.0;
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    // Redraw at most 10 times a second on a terminal; elsewhere every 10 %.
    if (tty_) {
      if (fraction < 1.0 && std::chrono::duration<double>(now - last_).count() < 0.1) return;
    } else {
      const int decile = static_cast<int>(fraction * 10.0);
      if (decile <= last_decile_ && fraction < 1.0) return;
      last_decile_ = decile;
    }
    last_ = now;
    const double left = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '-');
    std::fprintf(stderr, "%s[%s] %5.1f%%  t = %.4f / %.4f s  elapsed %.1f s  left %.1f s%s",
                 tty_ ? "\r" : "", bar.c_str(), 100.0 * fraction, t_s, duration_s, elapsed, left,
                 tty_ ? "" : "\n");
    if (tty_ && fraction >= 1.0) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  bool tty_;
  Clock::time_point start_;
  Clock::time_point last_{};
  int last_decile_ = -1;
};

}  // namespace quern::cli
