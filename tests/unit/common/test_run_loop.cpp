// Unit tests of the run loop (common/include/runout/common/run_loop.hpp) on a model whose every
// number is known: a block sliding at u(t) = max(u_0 - a t, 0) with a constant stable step.
// Expected values follow from the loop's contract: landing on the output times, one stop
// detector fed after every step, the time-series cadence, the final state as the last frame.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "runout/common/run_loop.hpp"
#include "runout/common/run_output.hpp"
#include "support/xmf_frame_times.hpp"

namespace fs = std::filesystem;
using namespace runout::common;

namespace {

// The block: E_k = u^2/2 (unit mass), front at x(t) (a unit layer from 0 to x), rest exact once
// u = 0 for a whole step.
class SlidingBlockModel final : public SteppedModel {
 public:
  SlidingBlockModel(bool exact_rest, Landing landing)
      : exact_rest_(exact_rest), landing_(landing) {}

  ModelTraits traits() const override {
    return {"block", "coulomb", 1, "cells", landing_, true, exact_rest_};
  }
  double stable_step() const override { return 0.004; }
  void advance(double dt) override {
    if (flag_ != nullptr && steps_ + 1 == raise_after_) *flag_ = SIGINT;
    const double before = speed();
    time_ += dt;
    ++steps_;
    const double after = speed();
    position_ += 0.5 * (before + after) * dt;
    at_rest_ = before == 0.0 && after == 0.0;
  }
  double time() const override { return time_; }
  long steps() const override { return steps_; }
  ModelEnergies energies() const override { return {0.5 * speed() * speed(), 0.0, 1.0}; }
  DepthProfile deposit_profile() const override {
    return {{0.0, position_, position_ + 1e-3}, {1.0, 1.0, 0.0}};
  }
  Snapshot snapshot() const override {
    Snapshot s;
    s.position = {position_, 0.0};
    s.scalars.emplace_back("velocity", std::vector<double>{speed()});
    return s;
  }
  bool exactly_at_rest() const override { return at_rest_; }
  PostStep after_step(double time, const ModelEnergies&) override {
    ++checks_;
    if (end_at_ > 0.0 && time >= end_at_) return {true, "block: told to end"};
    return {};
  }
  void finish(const LoopState& state, RunRecord& record) override {
    record.summary.counters["checks"] = static_cast<double>(checks_);
    record.summary.counters["ended_at_rest"] = state.end == RunEnd::at_rest ? 1.0 : 0.0;
  }

  // Checkpoints: the whole state of the block. With ready_every_ > 0 the block pretends to keep
  // state between steps that it does not save (as the ISPH model's kept preconditioner) and is
  // ready for a checkpoint only after every ready_every_-th step.
  bool checkpoint_ready() const override { return ready_every_ <= 0 || steps_ % ready_every_ == 0; }
  void save(CheckpointWriter& out) const override {
    if (!checkpoint_ready()) ADD_FAILURE() << "checkpoint written at step " << steps_;
    out.numbers("block", {time_, position_});
    out.integers("block.counts", {steps_, checks_, at_rest_ ? 1 : 0});
  }
  void restore(CheckpointReader& in) override {
    const std::vector<double> values = in.numbers("block");
    const std::vector<std::int64_t> counts = in.integers("block.counts");
    time_ = values.at(0);
    position_ = values.at(1);
    steps_ = static_cast<long>(counts.at(0));
    checks_ = static_cast<long>(counts.at(1));
    at_rest_ = counts.at(2) != 0;
  }

  double end_at_ = 0.0;  // > 0: after_step ends the run at this time
  // Raised after this many steps (a SIGINT in the middle of the run); 0: never.
  long raise_after_ = 0;
  volatile std::sig_atomic_t* flag_ = nullptr;
  long ready_every_ = 0;

 private:
  double speed() const {
    return std::max(0.0, 1.0 - 2.0 * time_);
  }  // u_0 = 1 m/s, a = 2 m/s^2: rest at 0.5 s
  bool exact_rest_;
  Landing landing_;
  double time_ = 0.0, position_ = 0.1;
  long steps_ = 0, checks_ = 0;
  bool at_rest_ = false;
};

CaseSpec block_case(double interval, std::vector<double> output_times) {
  CaseSpec spec;
  spec.name = "block";
  spec.column = {1.0, 1.0};
  spec.material.bulk_density = 1.0;  // E_0 = rho g d h^2 / 2 = 4.905 J/m
  spec.run.end_time = 2.0;
  spec.run.output_times = std::move(output_times);
  spec.run.time_series_interval = interval;
  spec.diagnostics.front_thickness = 0.5;
  spec.diagnostics.stop_kinetic_fraction = 1e-6;
  spec.diagnostics.stop_hold_time = 0.05;
  return spec;
}

fs::path scratch(const std::string& name) {
  const fs::path directory =
      fs::temp_directory_path() / ("runout_test_run_loop_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(directory);
  return directory;
}

RunRecord run_with_output(SteppedModel& model, const CaseSpec& spec, const fs::path& directory) {
  RunOutput output(directory.string(), RunMetadata{});
  return run_loop(model, spec, RunControl{&output, true});
}

TEST(RunLoop, StopTimeDoesNotDependOnTheTimeSeriesInterval) {
  std::vector<double> stop_times;
  for (const double interval : {0.0, 0.1, 0.37}) {
    SlidingBlockModel model(false, Landing::isph);
    const RunRecord record = run_loop(model, block_case(interval, {}), RunControl{});
    ASSERT_TRUE(record.summary.stop_time.has_value()) << interval;
    stop_times.push_back(*record.summary.stop_time);
    EXPECT_EQ(record.summary.counters.at("checks"), static_cast<double>(record.summary.steps))
        << interval;
  }
  // E_k = (1 - 2t)^2/2 falls below 4.905e-6 at t = 0.5 - 1.566e-3: the first step after it.
  EXPECT_NEAR(stop_times[0], 0.5, 0.004);
  EXPECT_EQ(stop_times[1], stop_times[0]);
  EXPECT_EQ(stop_times[2], stop_times[0]);
}

TEST(RunLoop, RowsComeAtEveryStepOrAtTheFirstStepAfterEachMultipleOfTheInterval) {
  SlidingBlockModel every(false, Landing::isph);
  const RunRecord all = run_loop(every, block_case(0.0, {}), RunControl{});
  EXPECT_EQ(all.time_series.size(),
            static_cast<std::size_t>(all.summary.steps + 1));  // t = 0 and each step
  SlidingBlockModel sparse(false, Landing::isph);
  const RunRecord some = run_loop(sparse, block_case(0.1, {}), RunControl{});
  ASSERT_GE(some.time_series.size(), 3u);
  for (std::size_t k = 1; k + 1 < some.time_series.size(); ++k) {
    const double t = some.time_series[k].time;
    EXPECT_GE(t, 0.1 * static_cast<double>(k) - 1e-12) << k;  // at or after the k-th multiple
    EXPECT_LT(t, 0.1 * static_cast<double>(k) + 0.004) << k;  // within a step of it
  }
  EXPECT_EQ(some.time_series.back().time, some.summary.end_time);  // and one of the last state
}

TEST(RunLoop, StepsLandOnTheOutputTimes) {
  for (const Landing landing : {Landing::isph, Landing::savage_hutter}) {
    SlidingBlockModel model(landing == Landing::savage_hutter, landing);
    const RunRecord record = run_loop(model, block_case(0.0, {0.0101, 0.2, 0.3333}), RunControl{});
    for (const double output : {0.0101, 0.2, 0.3333}) {
      const bool landed = std::any_of(
          record.time_series.begin(), record.time_series.end(),
          [&](const TimeSeriesRow& row) { return std::abs(row.time - output) <= 1e-15; });
      EXPECT_TRUE(landed) << output;
    }
  }
}

TEST(RunLoop, LastFrameIsTheFinalStateAtTheStop) {
  // No exact rest (as ISPH): the run ends at the established stop, after the last output time.
  const fs::path directory = scratch("stop");
  SlidingBlockModel model(false, Landing::isph);
  const RunRecord record = run_with_output(model, block_case(0.0, {0.1, 0.2}), directory);
  EXPECT_LT(record.summary.end_time, 1.0);
  const std::vector<double> times = runout::test_support::xmf_frame_times(directory / "run.xmf");
  ASSERT_EQ(times.size(), 3u);
  EXPECT_DOUBLE_EQ(times[0], 0.1);
  EXPECT_DOUBLE_EQ(times[1], 0.2);
  EXPECT_DOUBLE_EQ(times[2], record.summary.end_time);
  EXPECT_TRUE(fs::exists(
      directory / ("snapshot_" + std::string(6 - std::to_string(record.summary.steps).size(), '0') +
                   std::to_string(record.summary.steps) + ".h5")));
  fs::remove_all(directory);
}

TEST(RunLoop, AnEndAtRestFillsTheLaterOutputTimesAndEndsAtTheEndTime) {
  const fs::path directory = scratch("rest");
  SlidingBlockModel model(true, Landing::savage_hutter);
  const RunRecord record = run_with_output(model, block_case(0.0, {0.1, 1.0, 1.5}), directory);
  EXPECT_EQ(record.summary.counters.at("ended_at_rest"), 1.0);
  EXPECT_EQ(record.summary.end_time, 2.0);
  EXPECT_EQ(record.time_series.back().time, 2.0);  // a row at the end time, from the rest state
  const std::vector<double> times = runout::test_support::xmf_frame_times(directory / "run.xmf");
  EXPECT_EQ(times, (std::vector<double>{0.1, 1.0, 1.5, 2.0}));
  fs::remove_all(directory);
}

TEST(RunLoop, EmptyOutputTimesWriteTheFinalStateAlone) {
  for (const bool exact_rest : {false, true}) {
    const fs::path directory = scratch(exact_rest ? "empty_rest" : "empty_stop");
    SlidingBlockModel model(exact_rest, exact_rest ? Landing::savage_hutter : Landing::isph);
    const RunRecord record = run_with_output(model, block_case(0.0, {}), directory);
    EXPECT_EQ(runout::test_support::xmf_frame_times(directory / "run.xmf"),
              std::vector<double>{record.summary.end_time})
        << exact_rest;
    fs::remove_all(directory);
  }
}

TEST(RunLoop, TheModelCanEndTheRun) {
  SlidingBlockModel model(false, Landing::isph);
  model.end_at_ = 0.25;
  testing::internal::CaptureStderr();
  const RunRecord record = run_loop(model, block_case(0.0, {}), RunControl{nullptr, false});
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_NE(printed.find("block: told to end"), std::string::npos) << printed;
  EXPECT_GE(record.summary.end_time, 0.25);
  EXPECT_LT(record.summary.end_time, 0.25 + 0.004 + 1e-12);
  EXPECT_FALSE(record.summary.stopped);
}

// ---------------------------------------------------------------------------------------------
// Checkpoints: a run stopped by a request and resumed gives the uninterrupted run's record and
// frames exactly (run_loop.hpp).

TEST(RunLoop, AStopRequestWritesACheckpointFromWhichTheRunContinuesExactly) {
  for (const bool exact_rest : {false, true}) {
    const Landing landing = exact_rest ? Landing::savage_hutter : Landing::isph;
    const CaseSpec spec = block_case(0.05, {0.1, 0.3, 1.5});
    const fs::path whole = scratch(std::string("whole_") + (exact_rest ? "rest" : "stop"));
    SlidingBlockModel uninterrupted(exact_rest, landing);
    const RunRecord reference = run_with_output(uninterrupted, spec, whole);

    const fs::path parts = scratch(std::string("parts_") + (exact_rest ? "rest" : "stop"));
    volatile std::sig_atomic_t flag = 0;
    CheckpointControl checkpoint;
    checkpoint.path = (parts / "run.checkpoint").string();
    checkpoint.interval_s = 0.0;
    checkpoint.stop_requested = &flag;
    {
      SlidingBlockModel first(exact_rest, landing);
      first.flag_ = &flag;
      first.raise_after_ = 60;  // t = 0.24 s: after the frame at 0.1 s, before the one at 0.3 s
      RunOutput output(parts.string(), RunMetadata{});
      EXPECT_THROW(run_loop(first, spec, RunControl{&output, true, &checkpoint}), RunInterrupted);
    }
    ASSERT_TRUE(fs::exists(checkpoint.path));
    EXPECT_EQ(runout::test_support::xmf_frame_times(parts / "run.xmf"), std::vector<double>{0.1});
    // A snapshot written after the checkpoint (as by a run killed later) is removed on resume.
    std::ofstream(parts / "snapshot_000070.h5") << "stale";

    flag = 0;
    checkpoint.resume = true;
    SlidingBlockModel second(exact_rest, landing);
    RunOutput output(parts.string(), RunMetadata{});
    const RunRecord resumed = run_loop(second, spec, RunControl{&output, true, &checkpoint});

    ASSERT_EQ(resumed.time_series.size(), reference.time_series.size()) << exact_rest;
    for (std::size_t k = 0; k < reference.time_series.size(); ++k) {
      EXPECT_EQ(resumed.time_series[k].time, reference.time_series[k].time) << k;
      EXPECT_EQ(resumed.time_series[k].front_position, reference.time_series[k].front_position)
          << k;
      EXPECT_EQ(resumed.time_series[k].kinetic_energy, reference.time_series[k].kinetic_energy)
          << k;
    }
    EXPECT_EQ(resumed.summary.steps, reference.summary.steps);
    EXPECT_EQ(resumed.summary.end_time, reference.summary.end_time);
    EXPECT_EQ(resumed.summary.stop_time, reference.summary.stop_time);
    EXPECT_EQ(resumed.summary.runout, reference.summary.runout);
    EXPECT_EQ(resumed.summary.counters, reference.summary.counters);
    EXPECT_EQ(runout::test_support::xmf_frame_times(parts / "run.xmf"),
              runout::test_support::xmf_frame_times(whole / "run.xmf"));
    EXPECT_FALSE(fs::exists(parts / "snapshot_000070.h5"));
    fs::remove_all(whole);
    fs::remove_all(parts);
  }
}

TEST(RunLoop, CheckpointsWaitForAStepAfterWhichTheModelIsReady) {
  // A stop requested during step 61 of a model ready after every 4th step: the checkpoint is
  // written after step 64 and the run stops there; periodic checkpoints after every step are
  // written only at ready steps (the model's save() fails the test otherwise).
  const fs::path directory = scratch("ready");
  fs::create_directories(directory);
  volatile std::sig_atomic_t flag = 0;
  CheckpointControl checkpoint;
  checkpoint.path = (directory / "run.checkpoint").string();
  checkpoint.interval_s = 1e-9;  // due after every step
  checkpoint.stop_requested = &flag;
  SlidingBlockModel model(false, Landing::isph);
  model.ready_every_ = 4;
  model.flag_ = &flag;
  model.raise_after_ = 61;
  try {
    run_loop(model, block_case(0.0, {}), RunControl{nullptr, true, &checkpoint});
    ADD_FAILURE() << "the stop request did not stop the run";
  } catch (const RunInterrupted& stop) {
    EXPECT_NE(std::string(stop.what()).find("(step 64)"), std::string::npos) << stop.what();
  }
  EXPECT_EQ(model.steps(), 64);
  fs::remove_all(directory);
}

TEST(RunLoop, PeriodicCheckpointsAreWrittenAndAResumeChecksTheModel) {
  const fs::path directory = scratch("periodic");
  fs::create_directories(directory);
  CheckpointControl checkpoint;
  checkpoint.path = (directory / "run.checkpoint").string();
  checkpoint.interval_s = 1e-9;  // after every step
  SlidingBlockModel model(false, Landing::isph);
  const RunRecord record =
      run_loop(model, block_case(0.0, {}), RunControl{nullptr, true, &checkpoint});
  ASSERT_TRUE(fs::exists(checkpoint.path));
  // The last checkpoint is of a step before the end; resuming from it ends the same way.
  checkpoint.resume = true;
  SlidingBlockModel again(false, Landing::isph);
  const RunRecord resumed =
      run_loop(again, block_case(0.0, {}), RunControl{nullptr, true, &checkpoint});
  EXPECT_EQ(resumed.summary.steps, record.summary.steps);
  EXPECT_EQ(resumed.time_series.size(), record.time_series.size());
  EXPECT_EQ(resumed.time_series.back().time, record.time_series.back().time);

  // Another model's checkpoint (other traits) is refused, naming what differs.
  class OtherModel final : public SteppedModel {
   public:
    ModelTraits traits() const override {
      return {"other", "coulomb", 1, "cells", Landing::isph, true, false};
    }
    double stable_step() const override { return 1.0; }
    void advance(double) override {}
    double time() const override { return 0.0; }
    long steps() const override { return 0; }
    ModelEnergies energies() const override { return {0.0, 0.0, 1.0}; }
    DepthProfile deposit_profile() const override { return {{0.0, 1.0}, {1.0, 0.0}}; }
    Snapshot snapshot() const override { return {}; }
  } other;
  try {
    run_loop(other, block_case(0.0, {}), RunControl{nullptr, true, &checkpoint});
    ADD_FAILURE() << "expected a CheckpointError";
  } catch (const CheckpointError& error) {
    EXPECT_NE(std::string(error.what()).find("loop.model is 'block', this run's is 'other'"),
              std::string::npos)
        << error.what();
  }
  fs::remove_all(directory);
}

}  // namespace
