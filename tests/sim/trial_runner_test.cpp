// The trial runner (sim/trial_runner.h) steps exactly as the hand-written loops it replaced:
// "for k < round(duration / dt) while the plant stands" (simulate, the session's criteria)
// and "while t < to - 1e-12" (render), with the same records in the same order.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <vector>

#include "sim/gains.h"
#include "sim/plant_registry.h"
#include "sim/trial_config.h"
#include "sim/trial_runner.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

// Every record a run hands out, as plain numbers.
struct Recorder : StepSink {
  std::vector<double> values;
  std::vector<std::int64_t> steps;
  void onStep(const Simulation& s, const StepRecord& rec) override {
    EXPECT_EQ(s.stepIndex(), rec.step + 1);  // the simulation after the step
    steps.push_back(rec.step);
    values.insert(values.end(), {rec.t, rec.input, rec.mv_cmd, rec.mv});
    for (int i = 0; i < rec.state.size(); ++i) values.push_back(rec.state[i]);
    for (int i = 0; i < rec.displayed.size(); ++i) values.push_back(rec.displayed[i]);
  }
};

void record(const StepRecord& rec, std::vector<double>& out) {
  out.insert(out.end(), {rec.t, rec.input, rec.mv_cmd, rec.mv});
  for (int i = 0; i < rec.state.size(); ++i) out.push_back(rec.state[i]);
  for (int i = 0; i < rec.displayed.size(); ++i) out.push_back(rec.displayed[i]);
}

// The stick under delayed PD control (paper 001's model subject), with motor noise so the
// seeded generator is part of what must repeat.
TrialConfig stickTrial(double duration, double tau) {
  TrialConfig c;
  c.plant = PlantKind::StickCart;
  c.gains = {{"P", 1.2}, {"D", 0.2}};  // protocols/library/stick-critical-delay.toml
  c.reaction_delay = tau;
  c.visual_delay = 0.0105;
  c.motor_noise = 0.01;
  c.duration = duration;
  c.initial = {{"phi", 0.02}};
  return c;
}

TEST(TrialRunner, ModelRunEqualsTheHandLoopBitForBit) {
  const TrialConfig c = stickTrial(1.2345, 0.02);
  const ResolvedTrial r = resolve(c);
  Simulation by_hand(r.plant, r.spec);
  std::vector<double> want;
  const auto steps = static_cast<std::int64_t>(std::llround(c.duration / c.dt));
  for (std::int64_t k = 0; k < steps && by_hand.failure() == nullptr; ++k) {
    record(by_hand.stepModel(), want);
  }
  ASSERT_EQ(by_hand.failure(), nullptr) << "the test wants a run to the end";

  Simulation s(r.plant, r.spec);
  TrialRun run(s, durationSteps(c.duration, c.dt));
  EXPECT_EQ(run.drive(), Drive::Model);
  Recorder sink;
  run.runToEnd(sink);
  EXPECT_TRUE(run.finished());
  EXPECT_TRUE(run.reachedEnd());
  EXPECT_FALSE(run.fell());
  EXPECT_EQ(s.stepIndex(), 1235);  // round(1.2345 / 0.001)
  ASSERT_EQ(sink.values.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(sink.values[i]), std::bit_cast<std::uint64_t>(want[i]))
        << "value " << i;
  }
  EXPECT_EQ(sink.steps.front(), 0);
  EXPECT_EQ(sink.steps.back(), 1234);
}

TEST(TrialRunner, AFallEndsTheRunAtTheStepThatFailed) {
  // Far too long a delay for these gains (tau_crit of the stick is ~0.1 s): it falls.
  const TrialConfig c = stickTrial(20.0, 0.3);
  const ResolvedTrial r = resolve(c);
  Simulation s(r.plant, r.spec);
  TrialRun run(s, durationSteps(c.duration, c.dt));
  Recorder sink;
  run.runToEnd(sink);
  ASSERT_TRUE(run.fell());
  EXPECT_FALSE(run.reachedEnd());
  EXPECT_TRUE(run.finished());
  // The last step taken is the one whose new state failed, at failureTime.
  EXPECT_DOUBLE_EQ(s.failureTime(), s.time());
  EXPECT_EQ(sink.steps.back() + 1, s.stepIndex());
}

TEST(TrialRunner, InputDriveTakesEachStepsInputFromTheSource) {
  TrialConfig c;
  c.plant = PlantKind::BallBeam;
  c.actuation = Actuation::Position;
  c.model_subject = false;
  c.duration = 0.5;
  c.mapping.gain = 0.05;
  const ResolvedTrial r = resolve(c);
  const auto u = [](double t) { return 0.3 * std::sin(1.7 * t); };

  Simulation by_hand(r.plant, r.spec);
  std::vector<double> want;
  for (int k = 0; k < 500 && by_hand.failure() == nullptr; ++k) {
    record(by_hand.step(u(by_hand.time())), want);
  }

  Simulation s(r.plant, r.spec);
  TrialRun run(s, durationSteps(c.duration, c.dt));
  EXPECT_EQ(run.drive(), Drive::Input);
  Recorder sink;
  run.runToEnd(sink, [&](const Simulation& sim) { return StepInput{u(sim.time())}; });
  EXPECT_EQ(sink.values, want);

  // Without an input source the input drive has nothing to play.
  Simulation idle(r.plant, r.spec);
  TrialRun no_input(idle, 10);
  EXPECT_THROW(no_input.runToEnd(sink), std::logic_error);
}

TEST(TrialRunner, CommandDriveRecordsTheGivenInput) {
  TrialConfig c;
  c.plant = PlantKind::BallBeam;
  c.actuation = Actuation::Position;
  c.model_subject = false;
  const ResolvedTrial r = resolve(c);
  Simulation s(r.plant, r.spec);
  TrialRun run(s, 10, Drive::Command);
  const StepRecord& rec = run.stepOnce({0.25, 0.01});
  EXPECT_EQ(rec.input, 0.25);
  EXPECT_EQ(rec.mv_cmd, 0.01);
  EXPECT_EQ(s.stepIndex(), 1);
}

// stepsToReach(t, dt) is the count a loop "while k dt < t - 1e-12: step" reaches.
TEST(TrialRunner, StepsToReachIsTheLoopsCount) {
  for (const double dt : {1e-3, 1e-4, 0.3, 1.0 / 60.0, 0.002}) {
    for (const double t : {0.0, 1e-13, 0.001, 0.25, 1.0, 1.0 / 3.0, 2.7, 20.0, 123.456}) {
      std::int64_t k = 0;
      while (static_cast<double>(k) * dt < t - 1e-12) ++k;
      EXPECT_EQ(stepsToReach(t, dt), k) << "t = " << t << ", dt = " << dt;
    }
  }
  EXPECT_EQ(durationSteps(20.0, 1e-3), 20000);
  EXPECT_EQ(durationSteps(1.0, 0.3), 3);  // round(3.33): the criteria's count, not the loop's
  EXPECT_EQ(stepsToReach(1.0, 0.3), 4);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
