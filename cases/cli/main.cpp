// runout: how far does a dry granular collapse travel? Two models, one rheology.
//
// Sample runs:
//   build/runout run cases/column_collapse/group_a/a0.6.toml                 # both models, both rheologies
//   build/runout run CASE.toml --model sh --rheology mu_i --set savage_hutter.cells=800 --out out/x
//   build/runout check CASE.toml                                             # validate, print effective case
//   build/runout study convergence CASE.toml --model sh                      # error against run time
//   build/runout study spread CASE.toml --model sph --members 6              # ISPH run-to-run spread
//   build/runout study reference CASE.toml --model sph --rheology mu_i       # against other codes
//   build/runout study stability [--full]                                    # stiff and extreme cases, criteria
//   build/runout study work-precision CASE.toml --model both                 # error against wall time
//   build/runout sweep 'cases/column_collapse/group_a/*.toml' --model sh --jobs 2 --out out/sweep_a
//   build/runout benchmark sph --threads 1,2      # speed figures: build/runout_benchmark (benchmarks/)
//
// Description: an incompressible SPH model (Liang & He 2014, J. Mountain Sci. 11(6)) and a
// Savage–Hutter depth-averaged model (finite volumes, SUNDIALS ARKODE) of the same case file,
// with conventional Mohr–Coulomb or mu(I) (Jop et al. 2006) friction from one shared module.
// Exit status (also in README.md, "Using it", and --help):
//   0  ok
//   2  bad input: a case file, key or option (nothing run, nothing written)
//   3  a run went unstable or failed (run: no results written, --out unchanged)
//   4  a write error: disk full, read-only file system, no permission, I/O error (the message
//      names the file and the reason; earlier results are unchanged); for sweep also: not every
//      member finished yet
//   5  run: interrupted by SIGINT or SIGTERM, a checkpoint written (the message says where and
//      how to continue with --resume)
//   6  --check (run, study): a run outside a tolerance of the case's [check] table
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "runout/common/case_document.hpp"
#include "runout/common/checkpoint.hpp"
#include "runout/common/heap_reuse.hpp"
#include "runout/common/output/write_error.hpp"
#include "runout/version.hpp"
#include "sweep_case_services.hpp"
#include "sweep_cli.hpp"

namespace {

const char* const exit_statuses =
    "Exit status: 0 ok; 2 bad input (case file, key or option); 3 a run went unstable or failed; "
    "4 write error (disk full, read-only, permission, I/O; for sweep also: not every member "
    "finished); "
    "5 interrupted by SIGINT/SIGTERM, checkpoint written (continue with run --resume DIR); "
    "6 (--check) a run outside a tolerance of the case's [check] table.";

std::vector<CLI::Option*> out_options;  // every --out, to tell "--out ''" from no --out

void add_case_options(CLI::App& command, runout::app::CommonOptions& options, bool with_models) {
  command.add_option("case", options.case_path, "case file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  command
      .add_option("--set", options.overrides, "override a case key: section.key=value (repeatable)")
      ->allow_extra_args(false);
  if (with_models) {
    command.add_option("--model", options.model, "sph | sh | both")
        ->check(CLI::IsMember({"sph", "sh", "both"}))
        ->capture_default_str();
    command.add_option("--rheology", options.rheology, "coulomb | mu_i | newtonian | both")
        ->check(CLI::IsMember({"coulomb", "mu_i", "newtonian", "both"}))
        ->capture_default_str();
    out_options.push_back(command.add_option("--out", options.out_directory,
                                             "output directory (default out/<case name>)"));
    command.add_flag("--quiet", options.quiet, "no progress on stderr");
    command.add_flag(
        "--check", options.check,
        "measure every run against the case's [check] answers; exit status 6 if one is outside "
        "its tolerance");
  }
}

// `runout benchmark ARGS...` runs `runout_benchmark ARGS...` (benchmarks/), the program built next
// to this one.
int forward_to_benchmark(int argc, char** argv) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path program =
      (error ? std::filesystem::path(argv[0]) : self).parent_path() / "runout_benchmark";
  std::vector<char*> arguments{const_cast<char*>(program.c_str())};
  for (int i = 2; i < argc; ++i) arguments.push_back(argv[i]);
  arguments.push_back(nullptr);
  execv(program.c_str(), arguments.data());
  std::cerr << "runout: benchmark: cannot run " << program.string() << ": " << std::strerror(errno)
            << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "benchmark") return forward_to_benchmark(argc, argv);
  runout::common::keep_freed_heap_memory();  // a step's work arrays reuse the last step's pages
  CLI::App app{"runout: ISPH and Savage–Hutter runout of dry granular collapses"};
  app.set_version_flag("--version",
                       std::string(runout::code_version) + " (" + runout::git_revision + ")");
  app.require_subcommand(1);
  runout::app::CommonOptions options;
  for (int i = 0; i < argc; ++i) options.command_line += (i ? " " : "") + std::string(argv[i]);

  app.footer(exit_statuses);
  auto* run = app.add_subcommand("run", "run models on a case and print the runout table");
  add_case_options(*run, options, true);
  run->add_flag("--force", options.force,
                "replace the results in a non-empty --out (files runout does not write are kept)");
  run->add_option("--resume", options.resume_directory,
                  "continue the interrupted run of DIR (the same case, --set, --model, --rheology) "
                  "from its last checkpoint")
      ->type_name("DIR");
  run->add_option("--checkpoint-interval", options.checkpoint_interval,
                  "seconds of wall time between checkpoints (0: only on SIGINT/SIGTERM)")
      ->capture_default_str();
  run->add_flag("--print-case", options.print_case,
                "print the effective case (every default filled in) on stdout");
  run->add_option("--threads", options.threads,
                  "OpenMP threads; 0: as many as the cores that other processes leave free, "
                  "re-chosen every 0.5 s (at most OMP_NUM_THREADS or the cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  run->footer(exit_statuses);

  auto* check = app.add_subcommand("check", "validate a case file without running it");
  add_case_options(*check, options, false);

  auto* study = app.add_subcommand("study", "studies: error against run time");
  study->require_subcommand(1);
  auto* convergence = study->add_subcommand("convergence", "refinement ladders with fitted orders");
  add_case_options(*convergence, options, true);
  convergence->footer(exit_statuses);
  std::vector<std::string> ladders;
  convergence
      ->add_option("--ladder", ladders,
                   "section.key=v1,v2,... replaces the default ladders (repeatable)")
      ->allow_extra_args(false);

  auto* spread = study->add_subcommand(
      "spread", "run-to-run sensitivity of the ISPH model: an ensemble of perturbed lattices");
  add_case_options(*spread, options, true);
  spread->footer(exit_statuses);
  long members = 6;
  spread
      ->add_option("--members", members,
                   "ensemble size: the case as given plus members - 1 perturbed lattices")
      ->capture_default_str()
      ->check(CLI::Range(2L, 1000L));

  auto* stability = study->add_subcommand(
      "stability", "the stiff and extreme cases of both models against their written criteria");
  bool stability_full = false, stability_quiet = false;
  std::string stability_only;
  stability->add_flag("--full", stability_full,
                      "the stated resolutions (400 cells, 1 mm) instead of the coarse ones");
  stability->add_option("--only", stability_only, "run only these cases (comma-separated names)");
  stability->add_flag("--quiet", stability_quiet, "no progress on stderr");

  auto* reference = study->add_subcommand("reference",
                                          "a model against independent solutions of the case by "
                                          "other codes (case.reference_solutions)");
  add_case_options(*reference, options, true);
  std::string reference_directory;
  reference->add_option("--reference", reference_directory,
                        "directory of reference solutions with index.csv (default: the case's "
                        "case.reference_solutions)");

  auto* work_precision = study->add_subcommand("work-precision",
                                               "error against wall time: ladders of both models, "
                                               "against exact answers, the finest run or the law");
  add_case_options(*work_precision, options, true);
  work_precision->footer(exit_statuses);
  work_precision
      ->add_option(
          "--ladder", ladders,
          "section.key=v1,v2,... coarse to fine, replaces the default ladders (repeatable)")
      ->allow_extra_args(false);
  bool no_figure = false;
  work_precision->add_flag("--no-figure", no_figure, "do not draw work_precision.png");

  // Listed for --help only: main() hands `runout benchmark ...` to runout_benchmark before parsing.
  app.add_subcommand("benchmark",
                     "speed figures: runs runout_benchmark (see runout_benchmark --help)")
      ->allow_extras();

  runout::sweep::SweepOptions sweep_options;
  auto* sweep = runout::sweep::add_sweep_subcommand(app, sweep_options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int status = app.exit(error);
    return status == 0 ? 0 : 2;
  }

  for (const CLI::Option* out : out_options)
    options.out_given = options.out_given || out->count() > 0;

  try {
    if (*run) return runout::app::run_command(options);
    if (*check) return runout::app::check_command(options);
    if (*convergence) return runout::app::study_convergence_command(options, ladders);
    if (*spread) return runout::app::study_spread_command(options, members);
    if (*reference) return runout::app::study_reference_command(options, reference_directory);
    if (*stability)
      return runout::app::study_stability_command(stability_full, stability_only, stability_quiet);
    if (*work_precision)
      return runout::app::study_work_precision_command(options, ladders, !no_figure);
    if (*sweep) {
      sweep_options.command_line = options.command_line;
      return runout::app::sweep_command(sweep_options);
    }
  } catch (const runout::common::CaseError& error) {
    std::cerr << "runout: " << error.what() << "\n";
    return 2;
  } catch (const runout::common::CheckpointError& error) {
    std::cerr << "runout: cannot resume: " << error.what() << "\n";
    return 2;
  } catch (const runout::common::output::WriteError& error) {
    std::cerr << "runout: write error: " << error.what() << "\n";
    return 4;
  } catch (const std::invalid_argument& error) {
    std::cerr << "runout: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "runout: error: " << error.what() << "\n";
    return 3;
  }
  return 0;
}
