#pragma once
// The run loop of both models, written once. A model implements SteppedModel (below);
// run_loop() steps it from t = 0 to the case's end time and returns the record:
//
//  * Landing: each step is shortened so that the model lands on the next output time and on the
//    end time, by the model's rule (step_landing.hpp).
//  * Stop detection: the StopDetector (runout_metrics.hpp) gets E_k at t = 0 and after every
//    step, whatever the time-series interval.
//  * Time series: a row (time, the fronts of deposit_profile() at diagnostics.front_thickness_m
//    and at each extra thickness, E_k, E_g, E_m, mass) at t = 0; then after every step
//    (run.time_series_interval_s = 0), or at the first step at or after each multiple of the
//    interval; and one of the last state.
//  * Ending: at the end time; when the model's post-step check says so (after_step); or, with
//    the model's end_when_stopped, once the stop is established and
//      - for a model with exact_rest, the state is also exactly at rest (a fixed point of its
//        step): it is then the state at every later time, so the remaining output times and a
//        row at the end time are written from it and the run counts as having reached the end
//        time (summary.end_time);
//      - for any other model, the run has moved (E_k above the stop threshold at least once: a
//        column starts below it, at rest).
//  * Snapshots (control.output set and run.write_fields): at every output time in [0, end time]
//    and always the final state at the stop or end time as the last frame (summary.end_time;
//    with output_times empty, that frame alone). Frames written after an end at rest continue
//    the step numbers from the last step taken, since snapshot files are named by step.
//  * Progress on stderr (progress.hpp) unless control.quiet, and the summary: the deposit
//    metrics of the final deposit_profile() (runout_metrics.hpp), stop, steps, mass error, end
//    time and wall time; then the model adds its counters and extra outputs (finish).
// The loop writes snapshots only; the caller writes the record once (RunOutput::write_record).
//
//  * Checkpoints (control.checkpoint set; checkpoint.hpp, doc/tooling.md §12): between two steps
//    the loop's whole state is one LoopState and the model's is its own. Every interval_s of wall
//    time, and when stop_requested is raised (SIGINT/SIGTERM), at the first step after which the
//    model is ready (SteppedModel::checkpoint_ready), the loop writes both, with the
//    snapshot list of control.output and the wall time so far, to checkpoint->path; on a stop
//    request it then throws RunInterrupted. With checkpoint->resume the loop starts from that
//    file instead of t = 0: the model restores its state (SteppedModel::restore), the loop its
//    own, and the run continues as if it had never stopped (bit for bit for a model whose
//    restore is exact; summary.wall_time counts the time of every part).

#include <cstddef>
#include <string>

#include "runout/common/case_spec.hpp"
#include "runout/common/checkpoint.hpp"
#include "runout/common/run_control.hpp"
#include "runout/common/run_output.hpp"
#include "runout/common/run_record.hpp"
#include "runout/common/runout_metrics.hpp"
#include "runout/common/step_landing.hpp"

namespace runout::common {

// Integral quantities of the current state (run_record.hpp: per unit width when planar, of the
// whole body when axisymmetric).
struct ModelEnergies {
  double kinetic = 0.0;    // E_k [J/m] or [J]
  double potential = 0.0;  // E_g [J/m] or [J], datum at the bed foot of the back wall
  double mass = 0.0;       // [kg/m] or [kg]
};

// What a model tells the loop about itself, once.
struct ModelTraits {
  std::string model;            // summary.model and the progress label: "sph" | "savage_hutter"
  std::string rheology;         // summary.rheology
  long resolution = 0;          // summary.resolution
  std::string resolution_unit;  // "particles" | "cells"
  Landing landing = Landing::savage_hutter;
  bool end_when_stopped = true;  // the model's [sph] / [savage_hutter] end_when_stopped
  bool exact_rest = false;       // exactly_at_rest() can be true (a fixed point of the step)
};

// The answer of the model's post-step check.
struct PostStep {
  bool end_run = false;  // the run ends after this step (the state is recorded as usual)
  std::string message;   // why, printed on stderr unless quiet (may be empty)
};

enum class RunEnd { running, end_time, stopped, at_rest, model };

// The loop's state between two steps (what a checkpoint of the loop would hold).
struct LoopState {
  explicit LoopState(StopDetector detector) : stop(detector) {}
  double time = 0.0;              // [s] the loop's clock: the model's, read by its landing rule
  std::size_t next_output = 0;    // index of the next output time
  double next_row = 0.0;          // [s] time of the next time-series row (interval > 0)
  bool has_moved = false;         // E_k has been above the stop threshold
  bool frame_is_current = false;  // the last snapshot shows the current state
  double last_frame_time = -1.0;  // [s], < 0: no snapshot yet
  long rest_frames = 0;           // snapshots written after an end at rest
  RunEnd end = RunEnd::running;
  StopDetector stop;
  RunRecord record;  // the time series so far; the rest once the run has ended
};

class SteppedModel {
 public:
  virtual ~SteppedModel() = default;
  virtual ModelTraits traits() const = 0;
  virtual double stable_step() const = 0;  // [s]: the step the model's stability rules allow now
  virtual void advance(double dt) = 0;     // one step; throws SimulationError on instability
  virtual double time() const = 0;         // [s]: the model's own clock
  virtual long steps() const = 0;          // steps taken
  virtual ModelEnergies energies() const = 0;
  // Bed-normal thickness along the bed: the fronts of the time series and the final deposit.
  virtual DepthProfile deposit_profile() const = 0;
  // Fields of the current state; the loop sets the snapshot's time and step.
  virtual Snapshot snapshot() const = 0;
  // Only for traits().exact_rest: the state is a fixed point of the step.
  virtual bool exactly_at_rest() const { return false; }
  // After every step, with the loop's time and the new energies: a stability guard throws
  // SimulationError; a model whose run should end (its material left the domain) says so.
  virtual PostStep after_step(double /*time*/, const ModelEnergies& /*energies*/) { return {}; }
  // At the end, after the summary is filled (wall time included): the model's counters and
  // extra outputs (station profiles, ...).
  virtual void finish(const LoopState& /*state*/, RunRecord& /*record*/) {}
  // Checkpoints: everything the next steps read, so that restore() of a fresh model of the same
  // case continues exactly where save() was called. A model without them keeps these defaults,
  // which throw CheckpointError.
  virtual void save(CheckpointWriter& /*out*/) const;
  virtual void restore(CheckpointReader& /*in*/);
  // False while the model holds state between steps that save() does not write (a reused
  // preconditioner): the loop then defers a due or requested checkpoint to the next step where
  // this is true, so that a resumed run continues bit for bit.
  virtual bool checkpoint_ready() const { return true; }
};

RunRecord run_loop(SteppedModel& model, const CaseSpec& spec, const RunControl& control);

}  // namespace runout::common
