#pragma once
// The OpenMP team of a run, sized to the cores that other processes leave free
// (doc/decisions/0031-thread-team-sized-to-free-cores.md).
//
// The ISPH step synchronises its threads a few hundred times (every sparse product, dot product
// and neighbour pass ends at a barrier). When another process holds one of two cores, the thread
// that shares that core with it is descheduled for whole time slices (milliseconds), and every
// barrier waits for it: a 2-thread run on a 2-core machine with one busy process beside it took
// 12x its quiet wall time (issue #14). With one thread on the free core there are no barriers
// to wait at, and the run takes its 1-thread time.
//
// Every `interval_s` of wall time, update() reads the CPU time that the whole machine spent busy
// (/proc/stat: user, nice, system, irq, softirq, steal) and the CPU time of this process
// (CLOCK_PROCESS_CPUTIME_ID), and takes the difference as the cores that other processes used,
//   others = (busy_machine - busy_process) / wall                      [cores],
// at any priority (a nice 19 process in another session's autogroup gets a full share of the
// machine, so priority does not protect the run). The team is then
//   team = clamp(floor(cores - others + 1/4), 1, most),
// i.e. a thread is given up when others use more than a quarter of a core. A spinning thread
// of our own counts as ours, not as another's. The team is re-chosen at the next interval, so
// it grows back when the other process ends.

#include <chrono>

namespace runout::common {

// team = clamp(floor(cores - others + 1/4), 1, most); cores: the machine's, others: the cores
// other processes kept busy [cores], most: the largest team allowed.
int team_for_free_cores(int most, int cores, double others);

// CPU time of the whole machine and of this process, and the wall clock, at one moment.
struct CpuSample {
  double machine_busy_s = 0.0;  // [s] summed over the machine's cores (/proc/stat)
  double process_s = 0.0;       // [s] of this process, all its threads
  std::chrono::steady_clock::time_point wall;
  bool valid = false;  // /proc/stat could be read
};

CpuSample sample_cpu();

class ThreadBudget {
 public:
  // most: the largest team (e.g. omp_get_max_threads(): OMP_NUM_THREADS or the cores);
  // interval_s [s]: wall time between two decisions.
  explicit ThreadBudget(int most, double interval_s = 0.5);

  // Between steps: every interval_s, the team for the cores others left free
  // (omp_set_num_threads). Cheap otherwise (one clock read).
  void update();

  int team() const { return team_; }
  int most() const { return most_; }
  long changes() const { return changes_; }  // how often the team changed size
  double mean_team() const;                  // time-weighted mean team size over the run

 private:
  int most_;
  int cores_;
  double interval_s_;
  int team_;
  long changes_ = 0;
  CpuSample last_;
  std::chrono::steady_clock::time_point start_;
  double team_seconds_ = 0.0;  // integral of the team size over wall time [threads s]
};

}  // namespace runout::common
