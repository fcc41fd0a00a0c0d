// Replay rebuilds a trial from the database alone (config JSON, seed, logged inputs) and
// reproduces every logged value bit for bit; a changed log is found, to the step.

#include "data/replay.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>

#include "data/trial_store.h"
#include "tests/data/store_fixtures.h"

namespace balance::data {
namespace {
namespace BALANCE_UNITY_ID {

// A model-subject trial using every part of the input path: fractional visual delay, gamma
// kernel, noise, threshold, quantization, saturation, sampling and motor delay.
sim::TrialConfig everythingModel() {
  sim::TrialConfig c;
  c.plant = sim::PlantKind::StickCart;
  c.actuation = sim::Actuation::Effort;
  c.gains = {{"P", 1.5}, {"D", 0.15}, {"Px", 0.02}, {"Dx", 0.05}};  // balances for 3 s
  c.reaction_delay = 0.03;
  c.kernel = {sim::DelayKernel::Kind::Gamma, 3};
  c.visual_delay = 0.0125;
  c.thresholds = {{"phi", 1e-4}};
  c.motor_noise = 0.02;
  c.noise_period = 0.005;
  c.actuator.quantum = 0.001;
  c.actuator.saturation = 3.0;
  c.actuator.sampling_period = 0.002;
  c.actuator.motor_delay = 0.004;
  c.initial = {{"phi", 0.01}};
  c.duration = 3.0;
  c.seed = 12345;
  return c;
}

// A device trial: the reaction wheel driven by a scripted input through a dead zone.
sim::TrialConfig deviceTrial() {
  sim::TrialConfig c;
  c.plant = sim::PlantKind::ReactionWheel;
  c.actuation = sim::Actuation::Effort;
  c.model_subject = false;
  c.mapping.gain = 0.05;
  c.mapping.dead_zone = 0.1;
  c.visual_delay = 0.04;
  c.initial = {{"phi", 0.001}};
  c.duration = 2.0;
  return c;
}

std::string logTrial(const std::string& name, const sim::TrialConfig& c, long steps, bool device,
                     const StoreOptions& o = {}) {
  const std::string path = testing::tempDb(name);
  auto store = openTrialStore(path, o);
  store->beginSession(testing::sessionInfo());
  store->beginTrial(testing::trialInfo(c));
  const sim::ResolvedTrial r = sim::resolve(c);
  sim::Simulation s(r.plant, r.spec);
  for (long k = 0; k < steps && s.failure() == nullptr; ++k) {
    const double u = 0.6 * std::sin(3.1 * k * 1e-3) + 0.3 * std::sin(17.0 * k * 1e-3);
    store->sample(device ? s.step(u) : s.stepModel());
  }
  store->endTrial({s.failure() ? "fell" : "timed_out", s.failure() ? s.failureTime() : s.time(),
                   s.failure() ? s.failure() : "", "", std::nullopt});
  store->endSession("completed");
  return path;
}

// The SQL that replaces `from` by `to` in every logged trial's config JSON.
std::string configEdit(const std::string& from, const std::string& to) {
  return "UPDATE trials SET config_json = replace(config_json, '" + from + "', '" + to + "')";
}

void tamper(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK)
      << sqlite3_errmsg(db);
  sqlite3_close(db);
}

// Logs `c` as trial 1 of a new database `name` for 3000 steps, checks that at least
// `min_samples` were logged (else the test covers less) and that its model replay compares
// every step bit for bit. Then, with `from` replaced by `to` in the logged config JSON, the
// model replay is no longer bit-identical: `diff` grows above 0.
void expectModelReplayBitForBitUntilEdited(const std::string& name, const sim::TrialConfig& c,
                                           long min_samples, const std::string& from,
                                           const std::string& to, double ReplayReport::*diff) {
  const std::string path = logTrial(name, c, 3000, false);
  {
    TrialReader reader(path);
    ASSERT_GE(reader.trial(1)->n_samples.value_or(0), min_samples)
        << "the plant fell: the test covers less";
    const ReplayReport r = replayTrial(reader, 1, ReplayDrive::Model);
    EXPECT_EQ(r.steps_compared, r.steps_logged);
    EXPECT_TRUE(r.bit_identical);
    EXPECT_EQ(r.max_state_diff, 0.0);
    EXPECT_EQ(r.max_mv_cmd_diff, 0.0);
  }
  ASSERT_NO_FATAL_FAILURE(tamper(path, configEdit(from, to)));
  TrialReader changed(path);
  const ReplayReport rc = replayTrial(changed, 1, ReplayDrive::Model);
  EXPECT_FALSE(rc.bit_identical);
  EXPECT_GT(rc.*diff, 0.0);
}

TEST(Replay, AModelTrialReplaysBitForBit) {
  const std::string path = logTrial("replay_model", everythingModel(), 3000, false);
  TrialReader reader(path);
  ASSERT_EQ(reader.trial(1)->n_samples.value_or(0), 3000) << "the stick fell: the test covers less";
  for (ReplayDrive d : {ReplayDrive::Auto, ReplayDrive::Model, ReplayDrive::Command}) {
    const ReplayReport r = replayTrial(reader, 1, d);
    EXPECT_EQ(r.steps_compared, r.steps_logged);
    EXPECT_GT(r.steps_logged, 100);
    EXPECT_TRUE(r.complete);
    EXPECT_TRUE(r.bit_identical) << r.drive;
    EXPECT_EQ(r.max_state_diff, 0.0);
    EXPECT_EQ(r.max_perceived_diff, 0.0);
    EXPECT_EQ(r.max_mv_diff, 0.0);
    EXPECT_EQ(r.max_mv_cmd_diff, 0.0);
  }
  EXPECT_EQ(replayTrial(reader, 1).drive, "model");
}

// Coloured motor noise and an output lag (sim/subject_model.h) come back from the config JSON:
// the replay is bit for bit, and another noise time constant is found.
TEST(Replay, ColouredNoiseAndOutputLagReplayBitForBit) {
  sim::TrialConfig c = everythingModel();
  c.noise_tau = 0.03;
  c.output_lag = 0.02;
  expectModelReplayBitForBitUntilEdited("replay_coloured", c, 1001, "\"noise_tau\":0.03",
                                        "\"noise_tau\":0.06", &ReplayReport::max_mv_cmd_diff);
}

// The hand servo (sim/servo.h) and the interpolated motor noise come back from the config
// JSON: a model-subject trial of the ball under angle control replays bit for bit, and
// another servo frequency is found.
TEST(Replay, HandServoAndInterpolatedNoiseReplayBitForBit) {
  sim::TrialConfig c;
  c.plant = sim::PlantKind::BallBeam;
  c.actuation = sim::Actuation::Position;
  c.gains = {{"Px", 0.0896164}, {"Dx", 0.156697}};  // quickstart.toml's model subject
  c.reaction_delay = 0.1;
  c.motor_noise = 0.005;
  c.noise_period = 0.01;
  c.actuator.servo.wn = 70.5;
  c.initial = {{"x", 0.15}};
  c.duration = 3.0;
  expectModelReplayBitForBitUntilEdited("replay_servo", c, 3000, "\"servo_wn\":70.5",
                                        "\"servo_wn\":80.5", &ReplayReport::max_state_diff);
}

TEST(Replay, ADeviceTrialReplaysFromItsLoggedInput) {
  const std::string path = logTrial("replay_device", deviceTrial(), 2000, true);
  TrialReader reader(path);
  const ReplayReport r = replayTrial(reader, 1);
  EXPECT_EQ(r.drive, "input");
  EXPECT_GT(r.steps_logged, 500);  // the script tips the wheel over after ~0.8 s
  EXPECT_EQ(r.steps_compared, r.steps_logged);
  EXPECT_TRUE(r.bit_identical);
  EXPECT_EQ(r.max_state_diff, 0.0);
  EXPECT_TRUE(replayTrial(reader, 1, ReplayDrive::Command).bit_identical);
  EXPECT_THROW(replayTrial(reader, 1, ReplayDrive::Model), std::invalid_argument);
}

TEST(Replay, AFallIsReplayedAtTheSameStep) {
  sim::TrialConfig c = testing::ballTorqueConfig(30.0);
  c.reaction_delay = 0.16;  // unstable with these gains (tests/sim/closed_loop_test.cpp)
  const std::string path = logTrial("replay_fall", c, 30000, false);
  TrialReader reader(path);
  const ReplayReport r = replayTrial(reader, 1);
  ASSERT_EQ(r.outcome_logged.value_or(""), "fell");
  ASSERT_TRUE(r.fall_replayed_s.has_value());
  EXPECT_EQ(*r.fall_replayed_s, r.survival_logged_s.value_or(-1));
  EXPECT_TRUE(r.bit_identical);
}

TEST(Replay, AChangedSampleIsFoundAtItsStep) {
  const std::string path = logTrial("replay_tamper", everythingModel(), 1000, false);
  tamper(path, "UPDATE samples SET phi_dot = phi_dot + 1e-9 WHERE step = 500");
  TrialReader reader(path);
  const ReplayReport r = replayTrial(reader, 1);
  EXPECT_FALSE(r.bit_identical);
  EXPECT_EQ(r.worst_step, 500);
  EXPECT_EQ(r.worst_state, "phi_dot");
  EXPECT_NEAR(r.max_state_diff, 1e-9, 1e-15);
}

TEST(Replay, ChangedParametersAreFound) {
  // The typed columns are copies; replay reads the config JSON, which is what matters.
  const std::string path = logTrial("replay_params", everythingModel(), 1000, false);
  tamper(path, configEdit("\"seed\":12345", "\"seed\":12346"));
  TrialReader reader(path);
  const ReplayReport r = replayTrial(reader, 1);
  EXPECT_FALSE(r.bit_identical);  // another noise sequence
  EXPECT_GT(r.max_mv_cmd_diff, 0.0);
}

TEST(Replay, DroppedSamplesAreSkippedByTheModelAndStopADeviceReplay) {
  const std::string model = logTrial("replay_gap_model", everythingModel(), 1000, false);
  const std::string device = logTrial("replay_gap_device", deviceTrial(), 1000, true);
  // As a queue overflow leaves them: steps 300-349 missing.
  tamper(model, "DELETE FROM samples WHERE step BETWEEN 300 AND 349");
  tamper(device, "DELETE FROM samples WHERE step BETWEEN 300 AND 349");
  TrialReader m(model);
  const ReplayReport rm = replayTrial(m, 1);
  EXPECT_TRUE(rm.complete);
  EXPECT_TRUE(rm.bit_identical);
  EXPECT_EQ(rm.steps_compared, rm.steps_logged);
  TrialReader d(device);
  const ReplayReport rd = replayTrial(d, 1);
  EXPECT_FALSE(rd.complete);
  EXPECT_EQ(rd.steps_compared, 300);
  EXPECT_NE(rd.note.find("step 300 was not logged"), std::string::npos) << rd.note;
  EXPECT_TRUE(rd.bit_identical);
}

TEST(Replay, UnknownTrial) {
  const std::string path = logTrial("replay_unknown", deviceTrial(), 10, true);
  TrialReader reader(path);
  EXPECT_THROW(replayTrial(reader, 9), std::invalid_argument);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::data
