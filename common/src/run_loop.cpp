// The run loop of both models (run_loop.hpp).

#include "runout/common/run_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>
#include <thread>
#include <vector>

#include "runout/common/output/write_error.hpp"
#include "runout/common/progress.hpp"
#include "runout/common/thread_budget.hpp"

namespace runout::common {

namespace {

class Loop {
 public:
  Loop(SteppedModel& model, const CaseSpec& spec, const RunControl& control)
      : model_(model),
        spec_(spec),
        control_(control),
        traits_(model.traits()),
        front_thickness_(effective_front_thickness(spec)),
        write_fields_(control.output != nullptr && spec.run.write_fields),
        state_(StopDetector::for_case(spec)),
        progress_(traits_.model + " " + traits_.rheology, spec.run.end_time, control.quiet,
                  traits_.end_when_stopped) {
    for (double t : spec.run.output_times)
      if (t >= 0.0 && t <= spec.run.end_time) output_times_.push_back(t);
    std::sort(output_times_.begin(), output_times_.end());
  }

  RunRecord run() {
    const CheckpointControl* checkpoint = control_.checkpoint;
    if (checkpoint != nullptr && checkpoint->resume) {
      resume(*checkpoint);
    } else {
      start();
    }
    while (state_.end == RunEnd::running) {
      step();
      if (checkpoint != nullptr && state_.end == RunEnd::running) after_step(*checkpoint);
    }
    close();
    return std::move(state_.record);
  }

 private:
  void start();
  void step();
  void after_step(const CheckpointControl& checkpoint);
  void save(const std::string& path);
  void resume(const CheckpointControl& checkpoint);
  double wall_time() const {
    return wall_before_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  }
  void close();
  void observe(double time, const ModelEnergies& energies);
  bool row_due(double time) const;
  void add_row(double time, const ModelEnergies& energies);
  void write_frame(double time, long step);
  void write_due_frames(double time);
  void fill_summary(double reached);

  double target() const {
    return state_.next_output < output_times_.size() ? output_times_[state_.next_output]
                                                     : spec_.run.end_time;
  }

  SteppedModel& model_;
  const CaseSpec& spec_;
  const RunControl& control_;
  const ModelTraits traits_;
  const double front_thickness_;
  const bool write_fields_;
  std::vector<double> output_times_;  // in [0, end time], in order
  LoopState state_;
  Progress progress_;
  std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
  double wall_before_ = 0.0;  // [s] of wall time of the parts before a resume
  std::chrono::steady_clock::time_point last_checkpoint_ = wall_start_;
};

void Loop::start() {
  state_.record.extra_front_thicknesses = spec_.diagnostics.extra_front_thicknesses;
  state_.time = model_.time();
  state_.next_row = spec_.run.time_series_interval;
  const ModelEnergies initial = model_.energies();
  add_row(state_.time, initial);
  observe(state_.time, initial);
  write_due_frames(state_.time);
}

// One step landing on the next output or the end time, then everything the loop does after it.
void Loop::step() {
  if (control_.threads != nullptr) control_.threads->update();
  const double goal = target();
  const double dt = landing_step(traits_.landing, model_.time(), model_.stable_step(), goal);
  model_.advance(dt);
  double time = model_.time();
  if (traits_.landing == Landing::savage_hutter && lands_on(time, goal)) time = goal;
  state_.time = time;
  state_.frame_is_current = false;

  const ModelEnergies energies = model_.energies();
  observe(time, energies);
  const PostStep check = model_.after_step(time, energies);
  if (row_due(time)) add_row(time, energies);
  write_due_frames(time);
  progress_.update(time, model_.steps(), dt);

  if (check.end_run) {
    if (!control_.quiet && !check.message.empty()) std::cerr << check.message << "\n";
    state_.end = RunEnd::model;
  } else if (traits_.end_when_stopped && state_.stop.stopped()) {
    if (traits_.exact_rest && model_.exactly_at_rest()) state_.end = RunEnd::at_rest;
    if (!traits_.exact_rest && state_.has_moved) state_.end = RunEnd::stopped;
  }
  if (state_.end == RunEnd::running && !(time < spec_.run.end_time * (1.0 - 1e-12)))
    state_.end = RunEnd::end_time;
}

void Loop::observe(double time, const ModelEnergies& energies) {
  state_.stop.update(time, energies.kinetic);
  if (energies.kinetic > state_.stop.threshold()) state_.has_moved = true;
}

bool Loop::row_due(double time) const {
  const double interval = spec_.run.time_series_interval;
  return interval <= 0.0 || time >= state_.next_row - 1e-12 * interval;
}

void Loop::add_row(double time, const ModelEnergies& energies) {
  const DepthProfile profile = model_.deposit_profile();
  TimeSeriesRow row;
  row.time = time;
  row.front_position = front_position(profile, front_thickness_);
  for (double thickness : spec_.diagnostics.extra_front_thicknesses)
    row.extra_fronts.push_back(front_position(profile, thickness));
  row.kinetic_energy = energies.kinetic;
  row.potential_energy = energies.potential;
  row.mechanical_energy = energies.kinetic + energies.potential;
  row.mass = energies.mass;
  state_.record.time_series.push_back(row);
  const double interval = spec_.run.time_series_interval;
  if (interval > 0.0) {
    while (state_.next_row <= time + 1e-12 * interval) state_.next_row += interval;
  }
}

void Loop::write_frame(double time, long step) {
  Snapshot snapshot = model_.snapshot();
  snapshot.time = time;
  snapshot.step = step;
  control_.output->write_snapshot(snapshot);
  state_.last_frame_time = time;
  state_.frame_is_current = true;
}

void Loop::write_due_frames(double time) {
  while (state_.next_output < output_times_.size() &&
         output_times_[state_.next_output] <= time * (1.0 + 1e-12)) {
    if (write_fields_) write_frame(time, model_.steps());
    ++state_.next_output;
  }
}

// After the last step: the last row, what an end at rest implies for the later times, the final
// frame, the summary.
void Loop::close() {
  const double reached = model_.time();
  const double end_time = spec_.run.end_time;
  const ModelEnergies energies = model_.energies();
  if (state_.record.time_series.back().time < reached) add_row(reached, energies);
  if (state_.end == RunEnd::at_rest) {
    // The state is exactly at rest: it is the state at every later output time and at the end.
    for (; state_.next_output < output_times_.size(); ++state_.next_output) {
      if (write_fields_)
        write_frame(output_times_[state_.next_output], model_.steps() + (++state_.rest_frames));
    }
    if (reached < end_time) add_row(end_time, energies);
    if (write_fields_ && state_.last_frame_time < end_time * (1.0 - 1e-12))
      write_frame(end_time, model_.steps() + (++state_.rest_frames));
  } else if (write_fields_ && !state_.frame_is_current) {
    write_frame(state_.time, model_.steps());  // the final state: the last frame
  }
  progress_.finish(reached, model_.steps());
  fill_summary(reached);
  model_.finish(state_, state_.record);
}

// Between two steps: a checkpoint when the stop is requested (then RunInterrupted) or when the
// interval has passed, at the first step where the model is ready for one
// (SteppedModel::checkpoint_ready).
void Loop::after_step(const CheckpointControl& checkpoint) {
  if (checkpoint.step_delay_s > 0.0)
    std::this_thread::sleep_for(std::chrono::duration<double>(checkpoint.step_delay_s));
  if (!model_.checkpoint_ready()) return;
  if (checkpoint.stop_requested != nullptr && *checkpoint.stop_requested != 0) {
    save(checkpoint.path);
    std::ostringstream message;
    message << traits_.model << " " << traits_.rheology << " stopped at t = " << state_.time
            << " s (step " << model_.steps() << "); checkpoint written to " << checkpoint.path;
    throw RunInterrupted(message.str(), checkpoint.path);
  }
  const auto now = std::chrono::steady_clock::now();
  if (checkpoint.interval_s > 0.0 &&
      std::chrono::duration<double>(now - last_checkpoint_).count() >= checkpoint.interval_s) {
    // A periodic checkpoint that cannot be written (a full disk) does not end the run: the
    // previous one stays, and the run goes on to write its results, which report the error.
    try {
      save(checkpoint.path);
    } catch (const output::WriteError& error) {
      std::cerr << "runout: warning: checkpoint not written, the previous one is kept: "
                << error.what() << "\n";
    }
    last_checkpoint_ = std::chrono::steady_clock::now();
  }
}

// The loop's state, the snapshot list, the wall time so far, then the model's state.
void Loop::save(const std::string& path) {
  CheckpointWriter out;
  out.text("loop.model", traits_.model);
  out.text("loop.rheology", traits_.rheology);
  out.integer("loop.resolution", traits_.resolution);
  out.number("loop.wall_time", wall_time());
  out.number("loop.time", state_.time);
  out.integer("loop.next_output", static_cast<std::int64_t>(state_.next_output));
  out.number("loop.next_row", state_.next_row);
  out.integer("loop.has_moved", state_.has_moved ? 1 : 0);
  out.integer("loop.frame_is_current", state_.frame_is_current ? 1 : 0);
  out.number("loop.last_frame_time", state_.last_frame_time);
  out.integer("loop.rest_frames", state_.rest_frames);
  const StopDetector::State stop = state_.stop.state();
  out.numbers("loop.stop_below_since",
              stop.below_since ? std::vector<double>{*stop.below_since} : std::vector<double>{});
  out.integer("loop.stopped", stop.stopped ? 1 : 0);
  save_time_series(out, state_.record.time_series,
                   spec_.diagnostics.extra_front_thicknesses.size());
  out.integer("loop.has_output", control_.output != nullptr ? 1 : 0);
  if (control_.output != nullptr) control_.output->save_frames(out);
  model_.save(out);
  out.write(path);
}

void Loop::resume(const CheckpointControl& checkpoint) {
  CheckpointReader in = CheckpointReader::from_file(checkpoint.path);
  const auto expect_text = [&](const std::string& name, const std::string& expected) {
    const std::string found = in.text(name);
    if (found != expected)
      throw CheckpointError("checkpoint '" + checkpoint.path + "': " + name + " is '" + found +
                            "', this run's is '" + expected + "'");
  };
  expect_text("loop.model", traits_.model);
  expect_text("loop.rheology", traits_.rheology);
  const std::int64_t resolution = in.integer("loop.resolution");
  if (resolution != traits_.resolution)
    throw CheckpointError("checkpoint '" + checkpoint.path + "': " + std::to_string(resolution) +
                          " " + traits_.resolution_unit + ", this run has " +
                          std::to_string(traits_.resolution));
  wall_before_ = in.number("loop.wall_time");
  state_.record.extra_front_thicknesses = spec_.diagnostics.extra_front_thicknesses;
  state_.time = in.number("loop.time");
  state_.next_output = static_cast<std::size_t>(in.integer("loop.next_output"));
  state_.next_row = in.number("loop.next_row");
  state_.has_moved = in.integer("loop.has_moved") != 0;
  state_.frame_is_current = in.integer("loop.frame_is_current") != 0;
  state_.last_frame_time = in.number("loop.last_frame_time");
  state_.rest_frames = static_cast<long>(in.integer("loop.rest_frames"));
  StopDetector::State stop;
  const std::vector<double> below_since = in.numbers("loop.stop_below_since");
  if (!below_since.empty()) stop.below_since = below_since.front();
  stop.stopped = in.integer("loop.stopped") != 0;
  state_.stop.restore(stop);
  state_.record.time_series =
      restore_time_series(in, spec_.diagnostics.extra_front_thicknesses.size());
  if (state_.record.time_series.empty())
    throw CheckpointError("checkpoint '" + checkpoint.path + "': no time-series row");
  const bool had_output = in.integer("loop.has_output") != 0;
  if (had_output != (control_.output != nullptr))
    throw CheckpointError("checkpoint '" + checkpoint.path + "': written " +
                          (had_output ? "with" : "without") + " output files, resumed " +
                          (had_output ? "without" : "with"));
  if (control_.output != nullptr) control_.output->restore_frames(in);
  model_.restore(in);
  if (!in.at_end())
    throw CheckpointError("checkpoint '" + checkpoint.path + "': fields left after the model's");
  if (!control_.quiet)
    std::cerr << traits_.model << " " << traits_.rheology << ": resumed at t = " << state_.time
              << " s (step " << model_.steps() << ") from " << checkpoint.path << "\n";
}

void Loop::fill_summary(double reached) {
  RunRecord& record = state_.record;
  record.final_profile = model_.deposit_profile();
  RunSummary& summary = record.summary;
  summary.case_name = spec_.name;
  summary.model = traits_.model;
  summary.rheology = traits_.rheology;
  fill_deposit_metrics(spec_, record.time_series.front().front_position, record.final_profile,
                       state_.stop.stopped(), summary);
  summary.stopped = state_.stop.stopped();
  summary.stop_time = state_.stop.stop_time();
  summary.resolution = traits_.resolution;
  summary.resolution_unit = traits_.resolution_unit;
  summary.steps = model_.steps();
  summary.mass_error =
      std::abs(record.time_series.back().mass / record.time_series.front().mass - 1.0);
  summary.end_time = state_.end == RunEnd::at_rest ? spec_.run.end_time : reached;
  summary.wall_time = wall_time();
  if (const ThreadBudget* threads = control_.threads) {
    summary.counters["threads_most"] = threads->most();
    summary.counters["threads_mean"] = threads->mean_team();
    summary.counters["thread_team_changes"] = static_cast<double>(threads->changes());
  }
}

}  // namespace

void SteppedModel::save(CheckpointWriter& /*out*/) const {
  throw CheckpointError(traits().model + ": this model writes no checkpoints");
}

void SteppedModel::restore(CheckpointReader& /*in*/) {
  throw CheckpointError(traits().model + ": this model reads no checkpoints");
}

RunRecord run_loop(SteppedModel& model, const CaseSpec& spec, const RunControl& control) {
  return Loop(model, spec, control).run();
}

}  // namespace runout::common
