// runout_benchmark sph --under-load (benchmark_parts.hpp).

#include <omp.h>

#include <cstdio>
#include <memory>
#include <string>

#include "benchmark_parts.hpp"
#include "benchmark_support.hpp"
#include "runout/common/thread_budget.hpp"

namespace runout::app {

namespace {

struct LoadedRun {
  double wall = 0.0;  // [s]
  double mean_team = 0.0;
  double changes = 0.0;
  long steps = 0;
  double runout = 0.0;  // [m]
};

LoadedRun run_once(const std::string& path, double spacing, int most, bool fixed_team) {
  const std::vector<std::string> overrides = {"sph.spacing_m=" + std::to_string(spacing)};
  std::unique_ptr<common::ThreadBudget> budget;
  if (fixed_team) omp_set_num_threads(most);
  else budget = std::make_unique<common::ThreadBudget>(most);
  const double start = wall_clock();
  const auto record =
      timed_run(Model::sph, common::rheology::RheologyKind::coulomb, path, overrides, budget.get());
  LoadedRun run;
  run.wall = seconds_since(start);
  run.mean_team = fixed_team ? most : counter(record.summary, "threads_mean");
  run.changes = counter(record.summary, "thread_team_changes");
  run.steps = record.summary.steps;
  run.runout = record.summary.runout;
  return run;
}

void print_row(const char* label, const LoadedRun& run, double quiet_wall) {
  std::printf(
      "  %-44s wall %7.2f s  x%5.2f  mean team %.2f, %2.0f changes, %ld steps, runout %.5f m\n",
      label, run.wall, run.wall / quiet_wall, run.mean_team, run.changes, run.steps, run.runout);
}

}  // namespace

void benchmark_under_load(const std::string& headline, double spacing, int most, bool fixed_team) {
  std::printf(
      "ISPH under load: %s, dx = %g m, Mohr–Coulomb to rest, at most %d threads, load average "
      "%.2f before (target: x <= 2.2 beside a busy process)\n",
      headline.c_str(), spacing, most, load_average());
  const LoadedRun quiet = run_once(headline, spacing, most, false);
  print_row("alone, default team", quiet, quiet.wall);
  {
    const CompetingProcess busy(19);
    print_row("beside a busy nice 19 process, default team",
              run_once(headline, spacing, most, false), quiet.wall);
    if (fixed_team)
      print_row("beside a busy nice 19 process, fixed team",
                run_once(headline, spacing, most, true), quiet.wall);
  }
  {
    const CompetingProcess busy(0);
    print_row("beside a busy nice 0 process, default team",
              run_once(headline, spacing, most, false), quiet.wall);
  }
  std::printf("  load average %.2f after\n", load_average());
}

}  // namespace runout::app
