// runout_benchmark sph --scaling (benchmark_parts.hpp).

#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "benchmark_parts.hpp"
#include "benchmark_support.hpp"

namespace runout::app {

void benchmark_size_scaling(const std::string& headline) {
  std::printf(
      "ISPH cost and memory against size: %s, Mohr–Coulomb, %d thread%s, load average %.2f "
      "before (target: cost per particle-step within 20 %% from 4k to 64k particles)\n",
      headline.c_str(), omp_get_max_threads(), omp_get_max_threads() == 1 ? "" : "s",
      load_average());
  // repeats: a 54-step run of 4150 particles lasts under a second; the short sizes are run several
  // times and the median is reported with the range. Within one process the 4150-particle runs
  // agree to 5 % (0.94 .. 0.99 s); between processes of the same binary the median still moves
  // (0.91 to 1.07 s seen; benchmarks/README.md, issue #14, third round), so compare ratios from
  // one invocation only.
  struct Size {
    double spacing;   // [m]
    double end_time;  // [s]
    int repeats;
  };
  const Size sizes[] = {
      {0.001, 0.01, 7}, {0.0005, 0.01, 3}, {0.00025, 0.01, 1}, {0.000125, 0.0005, 1}};
  double first_cost = 0.0;
  double previous_peak = peak_resident_bytes();
  long previous_particles = 0;
  for (const Size& size : sizes) {
    const std::vector<std::string> overrides = {"sph.spacing_m=" + std::to_string(size.spacing),
                                                "run.end_time_s=" + std::to_string(size.end_time),
                                                "run.output_times_s=[]", "run.write_fields=false"};
    std::vector<double> walls;
    common::RunSummary summary;
    for (int repeat = 0; repeat < size.repeats; ++repeat) {
      const double start = wall_clock();
      const auto record =
          timed_run(Model::sph, common::rheology::RheologyKind::coulomb, headline, overrides);
      walls.push_back(seconds_since(start));
      summary = record.summary;  // the same steps and iterations in every repeat
    }
    std::sort(walls.begin(), walls.end());
    const double wall = walls[walls.size() / 2];  // the median (repeats are odd)
    const double particle_steps =
        static_cast<double>(summary.resolution) * static_cast<double>(summary.steps);
    const double cost = wall / particle_steps;  // [s per particle-step]
    if (first_cost == 0.0) first_cost = cost;
    const double peak = peak_resident_bytes();
    const double steps = static_cast<double>(summary.steps);
    std::printf(
        "  dx %.6f m, %7ld particles, t = 0 .. %.4f s: %5ld steps, wall %8.2f s (median of %d, "
        "%.2f .. %.2f), %.3g particle-steps/s, %.3f us per particle-step (x%.2f), PPE %.1f and "
        "viscous %.1f iterations per step, peak RSS %.1f MB (%.0f B per particle; %.0f B per "
        "added particle)\n",
        size.spacing, summary.resolution, size.end_time, summary.steps, wall, size.repeats,
        walls.front(), walls.back(), 1.0 / cost, 1e6 * cost, cost / first_cost,
        counter(summary, "ppe_iterations_mean"),
        steps > 0.0 ? counter(summary, "viscous_iterations_total") / steps : 0.0, peak / 1e6,
        peak / static_cast<double>(summary.resolution),
        previous_particles > 0 && peak > previous_peak
            ? (peak - previous_peak) / static_cast<double>(summary.resolution - previous_particles)
            : 0.0);
    previous_peak = peak;
    previous_particles = summary.resolution;
  }
  std::printf("  load average %.2f after\n", load_average());
}

}  // namespace runout::app
