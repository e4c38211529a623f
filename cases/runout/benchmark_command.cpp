// runout benchmark sh|sph|all [--cases DIR]
//
// Speed figures (never asserted in tests; the issue targets are printed next to them):
//   sh : the planar a = 2 collapse (Group A, d_i = 0.083 m, h_i = 0.166 m) with 1000 cells to rest,
//        target < 0.2 s wall on one core; every Group A, C and D case with both rheologies at the
//        case resolution, target < 5 s together.
//   sph: the 4150-particle a = 0.6 collapse (Group A, dx = 1 mm, Mohr–Coulomb) to rest, target
//        < 20 s wall on the 2-core machine: particle-steps per second, pressure-solver iterations
//        per step and the split of time between the solver phases (the solver's counters).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "case_loading.hpp"
#include "commands.hpp"
#include "model_runner.hpp"
#include "runout/common/rheology/material.hpp"

namespace runout::app {

namespace fs = std::filesystem;
using common::rheology::RheologyKind;

namespace {

common::RunRecord timed_run(Model model, RheologyKind rheology, const std::string& path,
                            const std::vector<std::string>& overrides) {
  const LoadedCase loaded = load_case(path, overrides);
  common::RunControl control{nullptr, true};
  return run_model(model, rheology, loaded, control);
}

void print_counters(const common::RunSummary& summary) {
  for (const auto& [name, value] : summary.counters) std::printf("    %-36s %.6g\n", name.c_str(), value);
}

std::vector<std::string> group_cases(const fs::path& directory, const std::vector<std::string>& groups) {
  std::vector<std::string> paths;
  for (const auto& group : groups) {
    const fs::path folder = directory / group;
    if (!fs::is_directory(folder)) throw std::invalid_argument("benchmark: no case folder " + folder.string());
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() == ".toml") paths.push_back(entry.path().string());
    }
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

void benchmark_sh(const fs::path& cases) {
  std::printf("Savage–Hutter benchmark (one thread)\n");
  const std::string tall = (cases / "group_a" / "a2.0.toml").string();
  for (const auto rheology : {RheologyKind::coulomb, RheologyKind::mu_i}) {
    const auto start = std::chrono::steady_clock::now();
    const auto record = timed_run(Model::savage_hutter, rheology, tall, {"savage_hutter.cells=1000"});
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("  a = 2, 1000 cells, %-8s: %s at t = %.3f s, %ld steps, wall %.3f s (target < 0.2 s), "
                "%.3g cell-steps/s\n",
                common::rheology::to_string(rheology).c_str(), record.summary.stopped ? "at rest" : "NOT at rest",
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
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      total += wall;
      ++runs;
      std::printf("  %-28s %-8s %5ld cells %7ld steps %s wall %.3f s\n", fs::path(path).filename().c_str(),
                  common::rheology::to_string(rheology).c_str(), record.summary.resolution, record.summary.steps,
                  record.summary.stopped ? "stopped" : "moving ", wall);
    }
  }
  std::printf("  Groups A, C, D: %d runs, total wall %.3f s (target < 5 s)\n", runs, total);
}

void benchmark_sph(const fs::path& cases) {
  std::printf("ISPH benchmark\n");
  const std::string shallow = (cases / "group_a" / "a0.6.toml").string();
  const auto start = std::chrono::steady_clock::now();
  const auto record = timed_run(Model::sph, RheologyKind::coulomb, shallow, {"sph.spacing_m=0.001"});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double particle_steps = static_cast<double>(record.summary.resolution) * static_cast<double>(record.summary.steps);
  std::printf("  a = 0.6, dx = 1 mm, coulomb: %ld particles, %ld steps, %s at t = %.3f s, wall %.2f s "
              "(target < 20 s), %.3g particle-steps/s\n",
              record.summary.resolution, record.summary.steps, record.summary.stopped ? "at rest" : "NOT at rest",
              record.summary.stop_time.value_or(record.summary.end_time), wall, particle_steps / wall);
  print_counters(record.summary);
}

}  // namespace

int benchmark_command(const std::string& which, const std::string& cases_directory, bool /*quiet*/) {
  const fs::path cases(cases_directory);
  if (which == "sh" || which == "all") benchmark_sh(cases);
  if (which == "sph" || which == "all") benchmark_sph(cases);
  return 0;
}

}  // namespace runout::app
