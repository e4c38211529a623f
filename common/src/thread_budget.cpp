// The OpenMP team sized to the free cores (thread_budget.hpp).

#include "runout/common/thread_budget.hpp"

#include <omp.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace runout::common {

int team_for_free_cores(int most, int cores, double others) {
  const double free_cores = static_cast<double>(cores) - std::max(0.0, others);
  const int team = static_cast<int>(std::floor(free_cores + 0.25));
  return std::clamp(team, 1, std::max(1, most));
}

namespace {

// Busy CPU seconds of the whole machine from the first line of /proc/stat ("cpu  user nice
// system idle iowait irq softirq steal guest guest_nice", in clock ticks; guest time is already
// part of user). false if the file cannot be read (not Linux, a restricted container).
bool machine_busy_seconds(double& seconds) {
  std::ifstream stat("/proc/stat");
  std::string line;
  if (!stat || !std::getline(stat, line)) return false;
  std::istringstream fields(line);
  std::string label;
  double user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
  if (!(fields >> label >> user >> nice >> system >> idle >> iowait >> irq >> softirq) ||
      label != "cpu")
    return false;
  fields >> steal;  // absent on old kernels
  const double ticks_per_second = static_cast<double>(sysconf(_SC_CLK_TCK));
  seconds = (user + nice + system + irq + softirq + steal) / ticks_per_second;
  return true;
}

double process_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

int machine_cores() {
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  return online > 0 ? static_cast<int>(online) : omp_get_num_procs();
}

}  // namespace

CpuSample sample_cpu() {
  CpuSample sample;
  sample.wall = std::chrono::steady_clock::now();
  sample.process_s = process_cpu_seconds();
  sample.valid = machine_busy_seconds(sample.machine_busy_s);
  return sample;
}

ThreadBudget::ThreadBudget(int most, double interval_s)
    : most_(std::max(1, most)),
      cores_(machine_cores()),
      interval_s_(interval_s),
      team_(most_),
      last_(sample_cpu()),
      start_(last_.wall) {
  omp_set_num_threads(team_);
}

void ThreadBudget::update() {
  if (most_ == 1) return;  // nothing to choose
  const auto now = std::chrono::steady_clock::now();
  const double wall = std::chrono::duration<double>(now - last_.wall).count();
  if (wall < interval_s_) return;
  const CpuSample sample = sample_cpu();
  team_seconds_ += team_ * wall;
  if (sample.valid && last_.valid) {
    const double others =
        ((sample.machine_busy_s - last_.machine_busy_s) - (sample.process_s - last_.process_s)) /
        wall;
    const int team = team_for_free_cores(most_, cores_, others);
    if (team != team_) {
      team_ = team;
      ++changes_;
      omp_set_num_threads(team_);
    }
  }
  last_ = sample;
}

double ThreadBudget::mean_team() const {
  const double total = std::chrono::duration<double>(last_.wall - start_).count();
  return total > 0.0 ? team_seconds_ / total : static_cast<double>(team_);
}

}  // namespace runout::common
