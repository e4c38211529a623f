#pragma once
// CPUs, memory and time a member asks Slurm for, estimated from the case size: particles or
// cells times an upper bound of the steps (to run.end_time_s; a run that stops ends earlier), at
// throughputs measured on the 2-core reference machine (one thread):
//   ISPH, granular:  1.1e5 particle-steps/s (2026-12-18, with the full deviatoric viscous
//                    stress: Group A a = 0.6 at dx = 1 mm, Coulomb, to rest, 1.11e5);
//                    1.27x on two threads (benchmarks/README.md, "Issue #14"); 0.6 x cpus beyond
//                    (a guess). The 3.0e5 of 2026-12-13 predates the deviatoric step.
//   Savage–Hutter:   1.3e7 cell-steps/s (a = 0.6, 2000 cells: 3535 steps in 0.55 s)
//   memory (max RSS): ISPH 16 MB + 9.5 kB per particle (2026-12-24, with the coupled viscous
//                    preconditioner and the kernel table: 36.6 MB at 4150, 535 MB at 66400,
//                    2395 MB at 265600 particles; doc/decisions/0027-memory-estimate-at-load.md); Savage–Hutter
//                    18.4 MB at 2000 cells
// The request is generous, since a task that overruns is killed: time 3x the estimate plus a
// minute, memory 2x the estimate and at least 256 MB. CPUs: 1 for the depth-averaged model
// (serial); ISPH 1 below 2000 particles, 2 below 50000, else 4 (2 measured, 4 a guess).
// --cpus-per-task, --mem-per-task and --time-per-task override them.

#include <string>

#include "case_services.hpp"

namespace runout::sweep {

struct TaskResources {
  int cpus = 1;
  long memory_mb = 256;
  long time_s = 60;              // the limit asked for
  double estimated_run_s = 0.0;  // the estimate itself (before the safety factor)
};

TaskResources estimate_member_resources(const CaseFacts& facts, const std::string& model);

// Slurm's time format: "M" minutes, "HH:MM:SS" or "D-HH:MM:SS".
std::string slurm_time(long seconds);

// Checks an override of --mem-per-task ("512", "512M", "2G": Slurm's --mem) or --time-per-task
// ("90" minutes, "MM:SS", "HH:MM:SS", "D-HH", "D-HH:MM", "D-HH:MM:SS"); throws
// std::invalid_argument naming the option, what was expected and what was found.
void check_slurm_memory(const std::string& option, const std::string& value);
void check_slurm_time(const std::string& option, const std::string& value);

}  // namespace runout::sweep
