#pragma once
// Subcommands of the runout executable. Each returns the process exit status (main.cpp):
// 0 success, 2 bad input (case file, option), 3 a run that went unstable, 5 (run) interrupted by
// SIGINT/SIGTERM with a checkpoint written, 6 (--check) a run outside a tolerance of the case's
// [check] table; a write error (status 4) is thrown as common::output::WriteError.

#include <string>
#include <vector>

namespace runout::app {

struct CommonOptions {
  std::string case_path;
  std::vector<std::string> overrides;  // --set section.key=value
  std::string model = "both";
  std::string rheology = "both";
  std::string out_directory;  // default: out/<case name>
  bool out_given = false;     // --out was given (also as --out '')
  bool quiet = false;
  bool check = false;  // --check: measure the runs against the case's [check] table
  std::string command_line;
  // run only
  bool force = false;                 // --force: replace the results in a non-empty --out
  std::string resume_directory;       // --resume DIR: continue the interrupted run of DIR
  double checkpoint_interval = 60.0;  // --checkpoint-interval [s of wall time]; 0: only on a signal
  bool print_case = false;            // --print-case: the effective case on stdout
  int threads = 0;  // --threads: OpenMP team; 0 sized to the free cores (thread_budget.hpp)
};

int run_command(const CommonOptions& options);
int check_command(const CommonOptions& options);
int study_convergence_command(const CommonOptions& options,
                              const std::vector<std::string>& ladders);
// The ISPH run-to-run spread over `members` runs (spread_command.cpp); options.model "sh" is refused.
int study_spread_command(const CommonOptions& options, long members);
// A model against the case's reference solutions (reference_command.cpp); `reference`: a
// directory overriding case.reference_solutions.
int study_reference_command(const CommonOptions& options, const std::string& reference);
// The stability suite (stability_suite.hpp): `full` at the stated resolutions, `only` a comma-
// separated list of case names (empty: all).
int study_stability_command(bool full, const std::string& only, bool quiet);
// Error against wall time over ladders (work_precision_command.cpp); `figure`: draw the PNGs.
int study_work_precision_command(const CommonOptions& options,
                                 const std::vector<std::string>& ladders, bool figure);

}  // namespace runout::app
