#pragma once
// What the driver hands a solver besides the physics and numerics: where to write, whether to
// print progress. Both solvers take it; neither knows the other.

#include <csignal>
#include <stdexcept>
#include <string>

namespace runout::common {

class RunOutput;
class ThreadBudget;

// Checkpoints of the run loop (run_loop.hpp, checkpoint.hpp; doc/tooling.md §12): where, how
// often, and the stop request that SIGINT/SIGTERM raise.
struct CheckpointControl {
  std::string path;          // the checkpoint file, rewritten atomically each time
  double interval_s = 60.0;  // [s] of wall time between periodic checkpoints; <= 0: none
  // Nonzero: the loop writes a checkpoint after the current step (or the first later one at which
  // the model is checkpoint_ready) and throws RunInterrupted.
  const volatile std::sig_atomic_t* stop_requested = nullptr;
  bool resume = false;        // start from the checkpoint at `path` instead of t = 0
  double step_delay_s = 0.0;  // [s] of sleep after every step: tests only (slow runs to kill)
};

struct RunControl {
  RunOutput* output = nullptr;                    // nullptr: compute the record only, write nothing
  bool quiet = true;                              // no progress on stderr
  const CheckpointControl* checkpoint = nullptr;  // nullptr: no checkpoints
  // nullptr: the OpenMP team stays as set; otherwise re-sized between steps to the free cores
  // (thread_budget.hpp), and the summary's counters say how (threads_*).
  ThreadBudget* threads = nullptr;
};

// A run stopped on request (SIGINT/SIGTERM) after writing its checkpoint: the message says where
// and at which time and step.
class RunInterrupted : public std::runtime_error {
 public:
  RunInterrupted(const std::string& message, std::string checkpoint)
      : std::runtime_error(message), checkpoint_(std::move(checkpoint)) {}
  const std::string& checkpoint() const { return checkpoint_; }

 private:
  std::string checkpoint_;
};

// A run that went unstable: the message names the particle or cell, the quantity and the time,
// e.g. "savage_hutter: cell 412 (s = 0.2063 m): depth = nan at t = 0.1234 s (step 812)".
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace runout::common
