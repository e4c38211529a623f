// Shared parts of runout_benchmark (benchmark_support.hpp).

#include "benchmark_support.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "case_loading.hpp"
#include "runout/common/run_control.hpp"

namespace runout::app {

common::RunRecord timed_run(Model model, common::rheology::RheologyKind rheology,
                            const std::string& path, const std::vector<std::string>& overrides,
                            common::ThreadBudget* threads) {
  const LoadedCase loaded = load_case(path, overrides);
  common::RunControl control{nullptr, true};
  control.threads = threads;
  return run_model(model, rheology, loaded, control);
}

double counter(const common::RunSummary& summary, const std::string& name) {
  const auto it = summary.counters.find(name);
  return it == summary.counters.end() ? 0.0 : it->second;
}

void print_counters(const common::RunSummary& summary) {
  for (const auto& [name, value] : summary.counters)
    std::printf("    %-36s %.6g\n", name.c_str(), value);
}

double load_average() {
  double load[3] = {0.0, 0.0, 0.0};
  getloadavg(load, 3);
  return load[0];
}

double wall_clock() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double seconds_since(double start) { return wall_clock() - start; }

double peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return 1024.0 * static_cast<double>(usage.ru_maxrss);  // ru_maxrss in kB on Linux
}

CompetingProcess::CompetingProcess(int nice_level) {
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("benchmark: fork failed for the competing process");
  if (pid_ == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlives the benchmark, however it ends
    setsid();
    [[maybe_unused]] const int niceness = nice(nice_level);  // -1: stays at the parent's
    volatile unsigned long spin = 0;
    for (;;) ++spin;
  }
}

CompetingProcess::~CompetingProcess() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

}  // namespace runout::app
