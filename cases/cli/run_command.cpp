// runout run CASE.toml [--model sph|sh|both] [--rheology coulomb|mu_i|both] [--set k=v]...
//                      [--out DIR | --resume DIR] [--force] [--checkpoint-interval S] [--print-case]
//
// 1. Read the case and overrides   2. Report the material's well-posedness
// 3. Open the result set of DIR (result_set.hpp): a staging directory beside DIR; a non-empty DIR
//    is refused unless --force (replace) or --resume (continue an interrupted command)
// 4. Run each model with each rheology into <staging>/<model>-<rheology>/, with checkpoints every
//    --checkpoint-interval seconds of wall time and on SIGINT/SIGTERM (then exit status 5)
// 5. Print the cross-model runout table, write deposits.csv and summary.json, and swap the whole
//    set into DIR, only if every run finished (a failed run: exit 3, DIR unchanged).
#include <omp.h>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "atomic_text.hpp"
#include "case_loading.hpp"
#include "check_session.hpp"
#include "commands.hpp"
#include "model_runner.hpp"
#include "output_directory.hpp"
#include "result_set.hpp"
#include "runout/common/case_document.hpp"
#include "runout/common/checkpoint.hpp"
#include "runout/common/profile_resampling.hpp"
#include "runout/common/rheology/mu_i.hpp"
#include "runout/common/run_output.hpp"
#include "runout/common/thread_budget.hpp"
#include "runout_table.hpp"
#include "stop_signals.hpp"
#include "wellposedness_report.hpp"

namespace runout::app {

namespace fs = std::filesystem;

namespace {

// The final deposits of all runs on the first depth-averaged run's cells (GSL linear
// interpolation), written to OUT/deposits.csv, and for each rheology run by both models the
// relative L1 difference of the two deposits.
void compare_deposits(std::ostream& out, const fs::path& directory, const fs::path& final_directory,
                      const std::vector<common::RunSummary>& runs,
                      const std::vector<common::DepthProfile>& deposits) {
  std::size_t grid = runs.size();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].model == "savage_hutter") {
      grid = i;
      break;
    }
  }
  if (grid == runs.size() || runs.size() < 2) return;
  const std::vector<double>& positions = deposits[grid].position;
  std::vector<std::vector<double>> columns;
  for (const auto& deposit : deposits)
    columns.push_back(common::resample_profile(deposit, positions));
  std::ostringstream csv;
  csv << "s_m";
  for (const auto& run : runs) csv << "," << run.model << "_" << run.rheology << "_thickness_m";
  csv << "\n";
  csv.precision(10);
  for (std::size_t k = 0; k < positions.size(); ++k) {
    csv << positions[k];
    for (const auto& column : columns) csv << "," << column[k];
    csv << "\n";
  }
  write_text_atomically(directory / "deposits.csv", csv.str());
  const fs::path path = final_directory / "deposits.csv";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (std::size_t j = 0; j < runs.size(); ++j) {
      if (runs[i].model == "savage_hutter" && runs[j].model == "sph" &&
          runs[i].rheology == runs[j].rheology) {
        out << "  deposit difference sph vs savage_hutter (" << runs[i].rheology
            << "): " << common::relative_profile_difference(deposits[i], deposits[j])
            << " (L1 of |h_sph - h_sh| over the covered bed; profiles in " << path.string()
            << ")\n";
      }
    }
  }
}

// What a resumed command must share with the interrupted one (result_set.hpp).
std::string run_plan(const CommonOptions& options, const LoadedCase& loaded) {
  return "model " + options.model + "\nrheology " + options.rheology + "\n" + loaded.effective_toml;
}

// The command that continues an interrupted one.
std::string resume_command(const CommonOptions& options, const fs::path& out) {
  std::string command = "runout run " + options.case_path + " --model " + options.model +
                        " --rheology " + options.rheology;
  for (const auto& assignment : options.overrides) command += " --set '" + assignment + "'";
  return command + " --resume " + out.string();
}

// A run that finished inside an interrupted command: its summary and deposit (result_set.hpp).
void save_finished_run(const fs::path& path, const common::RunRecord& record) {
  common::CheckpointWriter out;
  common::save_summary(out, record.summary);
  common::save_profile(out, "final_profile", record.final_profile);
  out.write(path.string());
}

common::RunRecord load_finished_run(const fs::path& path) {
  common::CheckpointReader in = common::CheckpointReader::from_file(path.string());
  common::RunRecord record;
  record.summary = common::restore_summary(in);
  record.final_profile = common::restore_profile(in, "final_profile");
  return record;
}

// [s] of sleep after every step: RUNOUT_TEST_STEP_DELAY_S, for the tests that kill a run midway
// (tests/smoke/test_resume.cpp); unset in every other use.
double test_step_delay() {
  const char* value = std::getenv("RUNOUT_TEST_STEP_DELAY_S");
  return value != nullptr ? std::atof(value) : 0.0;
}

}  // namespace

int run_command(const CommonOptions& options) {
  // 1. Read the case and overrides.
  LoadedCase loaded = load_case(options.case_path, options.overrides);
  const int most_threads = omp_get_max_threads();  // OMP_NUM_THREADS or the cores, before any run
  const auto models = parse_models(options.model);
  const auto rheologies = parse_rheologies(options.rheology);
  for (const auto model : models) {
    for (const auto rheology : rheologies) {
      if (model == Model::savage_hutter && rheology == common::rheology::RheologyKind::newtonian) {
        throw std::invalid_argument(
            "--rheology newtonian: the Savage–Hutter model has basal friction laws only "
            "(coulomb, mu_i); run newtonian with --model sph");
      }
    }
  }
  const bool resume = !options.resume_directory.empty();
  if (resume && (options.out_given || options.force))
    throw std::invalid_argument("--resume " + options.resume_directory +
                                ": the output directory is the one given; "
                                "leave out --out and --force");
  const fs::path out =
      resume ? checked_output_directory(options.resume_directory, "--resume")
      : options.out_given
          ? checked_output_directory(options.out_directory, "--out")
          : checked_output_directory(default_output_directory(loaded.spec.name).string(),
                                     "the default output directory");
  if (!(options.checkpoint_interval >= 0.0))
    throw std::invalid_argument("--checkpoint-interval: expected a number of seconds >= 0, found " +
                                std::to_string(options.checkpoint_interval));
  std::cout << "# runout run " << options.case_path << "\n";
  if (options.print_case) std::cout << "# effective case:\n" << loaded.effective_toml;
  std::cout << std::flush;

  // 2. Well-posedness of the mu(I) parameters (Barker et al. 2015), and whether the depth-averaged
  //    Coulomb bed (tan delta) and mu(I) bed (mu(I_bar) >= mu_s) start from the same friction.
  for (const auto rheology : rheologies) {
    if (rheology == common::rheology::RheologyKind::mu_i)
      report_wellposedness(loaded.spec.material, std::cerr);
  }
  for (const auto model : models) {
    if (model == Model::savage_hutter)
      report_bed_friction_consistency(loaded.spec.material, std::cerr);
  }

  // 3. The result set: everything goes to its staging directory first.
  StopSignals signals;
  const ResultSet::Mode mode = resume          ? ResultSet::Mode::resume
                               : options.force ? ResultSet::Mode::force
                                               : ResultSet::Mode::fresh;
  ResultSet set(out, mode, run_plan(options, loaded), std::cerr);

  // 4. Run each model with each rheology (with --check, measured against the case's answers).
  CheckSession checks(options.check, loaded, models, rheologies);
  std::vector<common::RunSummary> summaries;
  std::vector<common::DepthProfile> deposits;  // final profiles, in the order of summaries
  std::vector<std::string> failed;
  try {
    for (const auto model : models) {
      for (const auto rheology : rheologies) {
        const std::string name =
            model_short_name(model) + "-" + common::rheology::to_string(rheology);
        if (signals.requested())
          throw common::RunInterrupted("stopped before " + name + " started", "");
        if (fs::exists(set.finished_record(name))) {
          const common::RunRecord record = load_finished_run(set.finished_record(name));
          std::cout << "# " << name << ": finished before the interruption\n" << std::flush;
          summaries.push_back(record.summary);
          deposits.push_back(record.final_profile);
          checks.add(record);
          continue;
        }
        const std::string features = enabled_features(model, rheology, loaded);
        std::cout << "# " << name << " switched on: " << features << "\n" << std::flush;
        common::RunMetadata metadata{model_name(model),
                                     common::rheology::to_string(rheology),
                                     options.command_line,
                                     loaded.effective_toml,
                                     "",
                                     features};
        metadata.write_time_series = loaded.spec.run.write_time_series;
        metadata.coordinates = loaded.spec.geometry == common::Geometry::planar
                                   ? "s along the bed from the back wall, n normal to the bed [m]"
                                   : "r radius, z height [m]";
        common::CheckpointControl checkpoint;
        checkpoint.path = set.checkpoint(name).string();
        checkpoint.interval_s = options.checkpoint_interval;
        checkpoint.stop_requested = signals.flag();
        checkpoint.resume = fs::exists(set.checkpoint(name));
        checkpoint.step_delay_s = test_step_delay();
        try {
          common::RunRecord record;
          {
            common::RunOutput output(set.run_directory(name).string(), metadata);
            common::RunControl control{&output, options.quiet, &checkpoint};
            // --threads 0: the team follows the cores that other processes leave free.
            std::optional<common::ThreadBudget> threads;
            if (options.threads > 0) omp_set_num_threads(options.threads);
            else control.threads = &threads.emplace(most_threads);
            record = run_model(model, rheology, loaded, control);
            record.summary.case_name = loaded.spec.name;
            output.write_record(record);
          }
          save_finished_run(set.finished_record(name), record);
          fs::remove(set.checkpoint(name));
          summaries.push_back(record.summary);
          deposits.push_back(record.final_profile);
          checks.add(record);
        } catch (const common::SimulationError& error) {
          std::cerr << "runout: " << name << " went unstable: " << error.what() << "\n";
          checks.add_failed(model, rheology, error.what());
          failed.push_back(name);
        }
      }
    }
  } catch (const common::RunInterrupted& interrupted) {
    set.keep();
    std::cerr << "runout: interrupted by "
              << (signals.signal_number() == SIGINT ? "SIGINT" : "SIGTERM") << ": "
              << interrupted.what() << "\nrunout: nothing is written to " << out.string()
              << " yet; continue with:\n  " << resume_command(options, out) << "\n";
    return 5;
  }

  // 5. Runout table, deposits.csv, summary.json, and the set into place.
  print_runout_table(std::cout, loaded.spec, summaries);
  if (!failed.empty()) {
    set.discard();
    std::string names;
    for (const auto& name : failed) names += (names.empty() ? "" : ", ") + name;
    std::cerr << "runout: note: no results are written, since " << names << " failed; "
              << out.string() << (fs::exists(out) ? " is unchanged" : " is not created") << "\n";
    return 3;
  }
  compare_deposits(std::cout, set.staging(), out, summaries, deposits);
  common::write_summary_json((set.staging() / "summary.json").string(), summaries);
  const int status = checks.finish(std::cout, set.staging(), 0, out);
  set.commit(std::cerr);
  std::cout << "# results: " << (out / "summary.json").string() << "\n";
  return status;
}

int check_command(const CommonOptions& options) {
  LoadedCase loaded = load_case(options.case_path, options.overrides);
  std::cout << loaded.effective_toml;
  report_wellposedness(loaded.spec.material, std::cerr);
  std::cerr << options.case_path << ": valid\n";
  return 0;
}

}  // namespace runout::app
