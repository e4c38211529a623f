#include "resource_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <stdexcept>

namespace runout::sweep {

namespace {

// Measured 2026-12-18 (benchmarks/README.md, "Issue #14"): the granular collapse at 1 mm, one
// thread, 1.11e5 particle-steps/s, and 1.27x from a second thread (kept: faster since, so the
// request errs on the generous side); memory 9.5 kB per particle (2026-12-24, with the kernel
// table of pair_kernel.hpp; doc/decisions/0027-memory-estimate-at-load.md).
constexpr double sph_particle_steps_per_s = 1.1e5;
constexpr double sh_cell_steps_per_s = 1.3e7;
constexpr double base_memory_mb = 16.0;
constexpr double sph_memory_mb_per_particle = 9.5e-3;
constexpr double sh_memory_mb_per_cell = 1.0e-3;

double thread_speedup(int cpus) { return cpus <= 1 ? 1.0 : (cpus == 2 ? 1.27 : 0.6 * cpus); }

}  // namespace

TaskResources estimate_member_resources(const CaseFacts& facts, const std::string& model) {
  TaskResources resources;
  double memory_mb = base_memory_mb;
  if (model == "sph") {
    const auto particles = static_cast<double>(facts.sph_particles);
    resources.cpus = facts.sph_particles < 2000 ? 1 : (facts.sph_particles < 50000 ? 2 : 4);
    resources.estimated_run_s =
        particles * facts.sph_steps / sph_particle_steps_per_s / thread_speedup(resources.cpus);
    memory_mb += sph_memory_mb_per_particle * particles;
  } else {
    const auto cells = static_cast<double>(facts.sh_cells);
    resources.cpus = 1;
    resources.estimated_run_s = cells * facts.sh_steps / sh_cell_steps_per_s;
    memory_mb += sh_memory_mb_per_cell * cells;
  }
  resources.memory_mb = std::max(256L, static_cast<long>(std::ceil(2.0 * memory_mb)));
  const double limit = 3.0 * resources.estimated_run_s + 60.0;
  resources.time_s = static_cast<long>(std::ceil(limit / 60.0)) * 60;  // whole minutes
  return resources;
}

std::string slurm_time(long seconds) {
  const long days = seconds / 86400, hours = seconds / 3600 % 24, minutes = seconds / 60 % 60,
             rest = seconds % 60;
  char buffer[64];
  if (days > 0) {
    std::snprintf(buffer, sizeof buffer, "%ld-%02ld:%02ld:%02ld", days, hours, minutes, rest);
  } else {
    std::snprintf(buffer, sizeof buffer, "%02ld:%02ld:%02ld", hours, minutes, rest);
  }
  return buffer;
}

void check_slurm_memory(const std::string& option, const std::string& value) {
  if (!std::regex_match(value, std::regex("[1-9][0-9]*[KMGT]?"))) {
    throw std::invalid_argument(
        option + " " + value +
        ": expected a memory size as Slurm's --mem takes it (512, 512M, 2G), found '" + value +
        "'");
  }
}

void check_slurm_time(const std::string& option, const std::string& value) {
  static const std::regex forms(
      "[0-9]+|[0-9]+:[0-9]{1,2}|[0-9]+:[0-9]{1,2}:[0-9]{1,2}|[0-9]+-[0-9]{1,2}(:[0-9]{1,2}(:[0-9]{"
      "1,2})?)?");
  if (!std::regex_match(value, forms) || value == "0") {
    throw std::invalid_argument(
        option + " " + value +
        ": expected a time limit as Slurm's --time takes it (90 = minutes, HH:MM:SS, "
        "D-HH:MM:SS), found '" +
        value + "'");
  }
}

}  // namespace runout::sweep
