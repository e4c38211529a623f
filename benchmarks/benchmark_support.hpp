#pragma once
// What the parts of runout_benchmark share: a timed model run, counters, the load average,
// and a competing process (benchmarks/README.md).

#include <sys/types.h>
#include <string>
#include <vector>

#include "model_runner.hpp"
#include "runout/common/rheology/material.hpp"

namespace runout::app {

// One run of `path` with `overrides`, writing nothing; `threads`: the run loop's team budget
// (nullptr: the team stays as omp_set_num_threads left it).
common::RunRecord timed_run(Model model, common::rheology::RheologyKind rheology,
                            const std::string& path, const std::vector<std::string>& overrides,
                            common::ThreadBudget* threads = nullptr);

// A counter of the summary, 0 when the solver does not report it.
double counter(const common::RunSummary& summary, const std::string& name);

void print_counters(const common::RunSummary& summary);

double load_average();  // 1-minute load average
double seconds_since(double start);
double wall_clock();  // [s], steady clock

// Peak resident set of this process so far [bytes] (getrusage ru_maxrss).
double peak_resident_bytes();

// A process that keeps one core busy until stopped: a child in its own session (setsid), so
// that autogroup scheduling treats it as another user's job, at the given nice level.
class CompetingProcess {
 public:
  explicit CompetingProcess(int nice_level);
  ~CompetingProcess();
  CompetingProcess(const CompetingProcess&) = delete;
  CompetingProcess& operator=(const CompetingProcess&) = delete;

 private:
  pid_t pid_ = -1;
};

}  // namespace runout::app
