// Progress line on stderr (progress.hpp).

#include "runout/common/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace runout::common {

namespace {

constexpr auto redraw_interval = std::chrono::milliseconds(200);  // ~5 Hz on a terminal

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Progress::Progress(std::string label, double end_time, bool quiet)
    : label_(std::move(label)),
      end_time_(end_time),
      quiet_(quiet),
      terminal_(isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - redraw_interval) {}

void Progress::update(double time, long step, double dt) {
  if (quiet_) return;
  const double fraction = end_time_ > 0.0 ? std::clamp(time / end_time_, 0.0, 1.0) : 1.0;
  if (terminal_) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_draw_ < redraw_interval) return;
    last_draw_ = now;
    std::fprintf(stderr, "\r%s: t = %.4g / %.4g s (%3.0f %%), step %ld, dt = %.3g s, wall %.1f s   ",
                 label_.c_str(), time, end_time_, 100.0 * fraction, step, dt,
                 seconds_since(start_));
    std::fflush(stderr);
    return;
  }
  const int decile = static_cast<int>(std::floor(10.0 * fraction));
  if (decile <= last_decile_) return;
  last_decile_ = decile;
  if (decile < 1 || decile >= 10) return;  // 0 % says nothing; 100 % is finish()'s line
  std::fprintf(stderr, "%s: %d %% (t = %.4g / %.4g s), step %ld, dt = %.3g s, wall %.1f s\n",
               label_.c_str(), 10 * decile, time, end_time_, step, dt, seconds_since(start_));
}

void Progress::finish(double time, long step) {
  if (quiet_) return;
  if (terminal_) {
    std::fprintf(stderr, "\r%s: t = %.4g / %.4g s, done, %ld steps, wall %.1f s          \n",
                 label_.c_str(), time, end_time_, step, seconds_since(start_));
  } else {
    std::fprintf(stderr, "%s: done at t = %.4g s, %ld steps, wall %.1f s\n", label_.c_str(), time,
                 step, seconds_since(start_));
  }
  std::fflush(stderr);
}

}  // namespace runout::common
