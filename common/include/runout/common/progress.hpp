#pragma once
// Progress of a long run on stderr: one redrawn line on a terminal, a plain line every 10 % of
// the simulated time otherwise, nothing with --quiet. Call only outside OpenMP regions.

#include <chrono>
#include <string>

namespace runout::common {

class Progress {
 public:
  Progress(std::string label, double end_time, bool quiet);
  void update(double time, long step, double dt);
  void finish(double time, long step);

 private:
  std::string label_;
  double end_time_;
  bool quiet_;
  bool terminal_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace runout::common
