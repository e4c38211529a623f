// The OpenMP team sized to the free cores (runout/common/thread_budget.hpp).

#include <gtest/gtest.h>
#include <omp.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>
#include <vector>

#include "runout/common/thread_budget.hpp"

namespace runout::common {
namespace {

// The rule team = clamp(floor(cores - others + 1/4), 1, most) at its edges.
TEST(ThreadBudget, TeamIsTheCoresOthersLeaveFree) {
  EXPECT_EQ(team_for_free_cores(2, 2, 0.0), 2);   // a quiet machine: every core
  EXPECT_EQ(team_for_free_cores(2, 2, 0.2), 2);   // a fifth of a core used: keep both
  EXPECT_EQ(team_for_free_cores(2, 2, 0.3), 1);   // more than a quarter: give one up
  EXPECT_EQ(team_for_free_cores(2, 2, 1.0), 1);   // one busy process
  EXPECT_EQ(team_for_free_cores(2, 2, 5.0), 1);   // never fewer than one thread
  EXPECT_EQ(team_for_free_cores(8, 4, 0.0), 4);   // never more threads than cores
  EXPECT_EQ(team_for_free_cores(2, 16, 0.0), 2);  // nor more than allowed
  EXPECT_EQ(team_for_free_cores(4, 4, -0.1), 4);  // tick noise below zero counts as zero
}

// Busy child processes on every core: the budget must see them as others' load and shrink the
// team to one thread. The children are whole processes (their CPU time is not this process's),
// and the test itself only sleeps.
TEST(ThreadBudget, ShrinksToOneThreadWhenOthersHoldEveryCore) {
  if (!sample_cpu().valid) GTEST_SKIP() << "/proc/stat is not readable here";
  const int cores = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  std::vector<pid_t> children;
  for (int c = 0; c < cores; ++c) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      volatile unsigned long spin = 0;
      const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (std::chrono::steady_clock::now() < end) ++spin;
      _exit(0);
    }
    children.push_back(pid);
  }
  const int saved = omp_get_max_threads();
  {
    ThreadBudget budget(cores + 1, 0.3);
    EXPECT_EQ(budget.team(), cores + 1);
    for (int check = 0; check < 4; ++check) {
      std::this_thread::sleep_for(std::chrono::milliseconds(350));
      budget.update();
    }
    EXPECT_EQ(budget.team(), 1);
    EXPECT_EQ(omp_get_max_threads(), 1);
    EXPECT_GE(budget.changes(), 1);
  }
  for (const pid_t pid : children) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  omp_set_num_threads(saved);
}

}  // namespace
}  // namespace runout::common
