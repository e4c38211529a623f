// runout_benchmark sh|sph|all [--threads 1,2] [--case FILE] [--cases DIR]
// runout_benchmark sph --under-load [--spacing M] [--fixed-team]   (under_load.cpp)
// runout_benchmark sph --scaling                                   (size_scaling.cpp)
// (also as `runout benchmark ...`, which runs this program)
//
// Speed figures (never asserted in tests; the issue targets are printed next to them):
//   sh : the headline case (default CASES/group_a/a2.0.toml: the planar a = 2 collapse, d_i =
//        0.083 m, h_i = 0.166 m) with 1000 cells to rest, target < 0.2 s wall on one core; every
//        case of CASES/group_a, group_c and group_d with both rheologies at the case resolution,
//        target < 5 s together.
//   sph: the headline case (default CASES/group_a/a0.6.toml: the 4150-particle a = 0.6 collapse)
//        at dx = 1 mm with Mohr–Coulomb friction to rest, target <= 10 s wall on 2 threads of the
//        2-core machine, the second thread worth >= 1.7x, >= 0.5 M particle-steps/s (issue #14):
//        particle-steps per second, PPE and viscous iterations per step and the split of time
//        between the solver phases (the solver's counters), once per OpenMP thread count of
//        --threads (omp_set_num_threads), with the speed-up against the first count and the load
//        average before each run (the machine is shared); then the axisymmetric
//        CASES/group_b/a0.6.toml column against the planar CASES/group_a/a0.6.toml per
//        particle-step over the first 0.05 s, target at most 2x (issue #4).
// CASES is --cases, by default cases/column_collapse of the source tree this program was built
// from; --case FILE replaces the headline case of sh and sph (their resolution stays the
// benchmark's: 1000 cells, dx = 1 mm).
#include <omp.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "benchmark_parts.hpp"
#include "benchmark_support.hpp"
#include "case_loading.hpp"
#include "model_runner.hpp"
#include "runout/common/heap_reuse.hpp"
#include "runout/common/rheology/material.hpp"

namespace runout::app {

namespace fs = std::filesystem;
using common::rheology::RheologyKind;

namespace {

std::vector<std::string> group_cases(const fs::path& directory,
                                     const std::vector<std::string>& groups) {
  std::vector<std::string> paths;
  for (const auto& group : groups) {
    const fs::path folder = directory / group;
    if (!fs::is_directory(folder))
      throw std::invalid_argument("benchmark: no case folder " + folder.string());
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() == ".toml") paths.push_back(entry.path().string());
    }
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

void benchmark_sh(const fs::path& cases, const std::string& headline) {
  std::printf("Savage–Hutter benchmark (one thread)\n");
  const std::string tall = headline.empty() ? (cases / "group_a" / "a2.0.toml").string() : headline;
  for (const auto rheology : {RheologyKind::coulomb, RheologyKind::mu_i}) {
    const auto start = std::chrono::steady_clock::now();
    const auto record =
        timed_run(Model::savage_hutter, rheology, tall, {"savage_hutter.cells=1000"});
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "  a = 2, 1000 cells, %-8s: %s at t = %.3f s, %ld steps, wall %.3f s (target < 0.2 s), "
        "%.3g cell-steps/s\n",
        common::rheology::to_string(rheology).c_str(),
        record.summary.stopped ? "at rest" : "NOT at rest",
        record.summary.stop_time.value_or(record.summary.end_time), record.summary.steps, wall,
        1000.0 * static_cast<double>(record.summary.steps) / wall);
    print_counters(record.summary);
  }
  const auto paths = group_cases(cases, {"group_a", "group_c", "group_d"});
  double total = 0.0;
  int runs = 0;
  for (const auto& path : paths) {
    for (const auto rheology : {RheologyKind::coulomb, RheologyKind::mu_i}) {
      const auto start = std::chrono::steady_clock::now();
      const auto record = timed_run(Model::savage_hutter, rheology, path, {});
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      total += wall;
      ++runs;
      std::printf("  %-28s %-8s %5ld cells %7ld steps %s wall %.3f s\n",
                  fs::path(path).filename().c_str(), common::rheology::to_string(rheology).c_str(),
                  record.summary.resolution, record.summary.steps,
                  record.summary.stopped ? "stopped" : "moving ", wall);
    }
  }
  std::printf("  Groups A, C, D: %d runs, total wall %.3f s (target < 5 s)\n", runs, total);
}

double process_cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

void benchmark_sph(const fs::path& cases, const std::string& headline, std::vector<int> threads) {
  // The wait policy changes the 2-thread figures by 20 % or more (benchmarks/README.md).
  const char* wait_policy = std::getenv("OMP_WAIT_POLICY");
  std::printf("ISPH benchmark (OMP_WAIT_POLICY=%s)\n", wait_policy ? wait_policy : "unset");
  if (threads.empty()) threads.push_back(omp_get_max_threads());
  const std::string shallow =
      headline.empty() ? (cases / "group_a" / "a0.6.toml").string() : headline;
  double first_rate = 0.0;
  for (const int count : threads) {
    omp_set_num_threads(count);
    const double load = load_average();
    const double cpu_start = process_cpu_seconds();
    const auto start = std::chrono::steady_clock::now();
    const auto record =
        timed_run(Model::sph, RheologyKind::coulomb, shallow, {"sph.spacing_m=0.001"});
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = process_cpu_seconds() - cpu_start;
    const common::RunSummary& summary = record.summary;
    const double steps = static_cast<double>(summary.steps);
    const double particle_steps = static_cast<double>(summary.resolution) * steps;
    const double rate = particle_steps / wall;
    if (first_rate == 0.0) first_rate = rate;
    std::printf(
        "  a = 0.6, dx = 1 mm, coulomb, %d thread%s (load average %.2f before): %ld particles, %ld "
        "steps, "
        "%s at t = %.3f s, runout %.5f m, wall %.2f s (target <= 10 s on 2 threads), cpu %.2f s, "
        "%.3g "
        "particle-steps/s "
        "(x%.2f against %d thread%s)\n",
        count, count == 1 ? "" : "s", load, summary.resolution, summary.steps,
        summary.stopped ? "at rest" : "NOT at rest", summary.stop_time.value_or(summary.end_time),
        summary.runout, wall, cpu, rate, rate / first_rate, threads.front(),
        threads.front() == 1 ? "" : "s");
    std::printf("    iterations per step: PPE %.1f, viscous %.1f (both components)\n",
                counter(summary, "ppe_iterations_mean"),
                steps > 0.0 ? counter(summary, "viscous_iterations_total") / steps : 0.0);
    double timed = 0.0;
    for (const auto& [name, value] : summary.counters)
      if (name.size() > 8 && name.compare(name.size() - 8, 8, "_seconds") == 0) timed += value;
    std::printf("    time split:");
    for (const auto& [name, value] : summary.counters)
      if (name.size() > 8 && name.compare(name.size() - 8, 8, "_seconds") == 0)
        std::printf(" %s %.2f s (%.0f %%)", name.substr(0, name.size() - 8).c_str(), value,
                    timed > 0.0 ? 100.0 * value / timed : 0.0);
    std::printf(", untimed %.2f s\n", wall - timed);
    print_counters(summary);
  }
}

// Axisymmetric against planar cost per particle-step (issue #4 target: at most 2x): the Group B
// a = 0.6 column at its case resolution and the Group A a = 0.6 column at dx = 1 mm, both
// Mohr–Coulomb over the same 0.05 s of the collapse, back to back on `threads` threads.
void benchmark_axisymmetric_cost(const fs::path& cases, int threads) {
  omp_set_num_threads(threads);
  std::printf(
      "ISPH axisymmetric against planar cost per particle-step (%d thread%s, t = 0 .. 0.05 s)\n",
      threads, threads == 1 ? "" : "s");
  double cost[2] = {0.0, 0.0};
  const std::string paths[2] = {(cases / "group_a" / "a0.6.toml").string(),
                                (cases / "group_b" / "a0.6.toml").string()};
  const char* names[2] = {"planar group A a = 0.6, dx = 1 mm",
                          "axisymmetric group B a = 0.6 (case dx)"};
  for (int k = 0; k < 2; ++k) {
    const double load = load_average();
    std::vector<std::string> overrides = {"run.end_time_s=0.05", "run.write_fields=false",
                                          "run.output_times_s=[]"};
    if (k == 0) overrides.push_back("sph.spacing_m=0.001");
    const auto start = std::chrono::steady_clock::now();
    const auto record = timed_run(Model::sph, RheologyKind::coulomb, paths[k], overrides);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double particle_steps =
        static_cast<double>(record.summary.resolution) * static_cast<double>(record.summary.steps);
    cost[k] = wall / particle_steps;
    const double steps = static_cast<double>(record.summary.steps);
    std::printf(
        "  %-40s %ld particles, %ld steps, wall %.2f s, %.3g particle-steps/s, PPE %.1f and "
        "viscous %.1f iterations per step (load average %.2f before)\n",
        names[k], record.summary.resolution, record.summary.steps, wall, 1.0 / cost[k],
        counter(record.summary, "ppe_iterations_mean"),
        steps > 0.0 ? counter(record.summary, "viscous_iterations_total") / steps : 0.0, load);
  }
  std::printf("  axisymmetric / planar cost per particle-step: %.2f (target <= 2)\n",
              cost[1] / cost[0]);
}

}  // namespace

}  // namespace runout::app

int main(int argc, char** argv) {
  runout::common::keep_freed_heap_memory();  // as runout itself (doc/decisions/0032)
  CLI::App app{
      "runout_benchmark: speed figures of the Savage–Hutter and ISPH models "
      "(benchmarks/README.md)"};
  std::string which = "all";
  std::string cases_directory = std::string(RUNOUT_SOURCE_DIR) + "/cases/column_collapse";
  std::string headline;
  std::vector<int> threads;
  bool under_load = false, scaling = false, fixed_team = false;
  double spacing = 0.001;
  app.add_option("which", which, "sh | sph | all")
      ->check(CLI::IsMember({"sh", "sph", "all"}))
      ->capture_default_str();
  app.add_option("--threads", threads,
                 "OpenMP thread counts of the sph benchmark, e.g. 1,2 (default: OMP_NUM_THREADS)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  app.add_option("--case", headline,
                 "case file of the headline run (default: CASES/group_a/a2.0.toml for sh, "
                 "CASES/group_a/a0.6.toml for sph)")
      ->check(CLI::ExistingFile);
  app.add_flag("--under-load", under_load,
               "sph: only the headline run alone and beside a busy process (the default team)");
  app.add_flag("--fixed-team", fixed_team,
               "--under-load: also with the team fixed at OMP_NUM_THREADS beside the busy process "
               "(slow: 7x to 110x the quiet wall time)");
  app.add_option("--spacing", spacing, "--under-load: dx of the headline run [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--scaling", scaling,
               "sph: only the cost and memory per particle at dx = 1, 0.5, 0.25, 0.125 mm");
  app.add_option("--cases", cases_directory, "CASES: the directory of the Group case files")
      ->check(CLI::ExistingDirectory)
      ->capture_default_str();
  try {
    app.parse(argc, argv);
    const std::filesystem::path cases(cases_directory);
    if (which == "sh" || which == "all") runout::app::benchmark_sh(cases, headline);
    const std::string shallow =
        headline.empty() ? (cases / "group_a" / "a0.6.toml").string() : headline;
    if (under_load || scaling) {
      if (!threads.empty()) omp_set_num_threads(threads.front());
      if (under_load)
        runout::app::benchmark_under_load(shallow, spacing, omp_get_max_threads(), fixed_team);
      if (scaling) runout::app::benchmark_size_scaling(shallow);
      return 0;
    }
    if (which == "sph" || which == "all") {
      runout::app::benchmark_sph(cases, headline, threads);
      runout::app::benchmark_axisymmetric_cost(
          cases, threads.empty() ? omp_get_max_threads() : threads.front());
    }
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : 2;  // --help: 0; bad arguments: 2, as runout
  } catch (const std::exception& error) {
    std::cerr << "runout_benchmark: error: " << error.what() << "\n";
    return 3;
  }
  return 0;
}
