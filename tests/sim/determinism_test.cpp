// Determinism: the same inputs give bit-identical states. A scripted 20 s run of each plant
// is hashed (SHA-256 of every state's raw doubles) twice, and against a golden value: a
// change of the golden hash means the physics changed, on purpose or not. Regenerate only
// on purpose: run this test, read the printed hash, and update kGolden with the reason in
// the commit message.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "data/digest.h"
#include "sim/plant_registry.h"
#include "sim/simulation.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

// A scripted input: a few sines, so every plant moves without falling too early.
double script(long k) {
  const double t = k * 1e-3;
  return 0.3 * std::sin(1.7 * t) + 0.1 * std::sin(7.3 * t + 0.4);
}

std::string hashRun(PlantKind kind, Actuation a, double gain, ServoKind servo = ServoKind::Hand) {
  SimulationSpec spec;
  spec.actuation = a;
  spec.actuator.servo.kind = servo;
  spec.mapping.gain = gain;
  spec.visual_delay = 0.0805;  // fractional: exercises the interpolation
  spec.initial = State::Zero(2 * makePlant(kind)->dof());
  spec.initial[0] = 0.01;
  Simulation s(makePlant(kind, {}), spec);
  data::Sha256 h;
  for (long k = 0; k < 20000; ++k) {
    const StepRecord& r = s.step(script(k));
    h.update(r.state.data(), sizeof(double) * r.state.size());
    h.update(r.displayed.data(), sizeof(double) * r.displayed.size());
  }
  return h.hex();
}

struct Case {
  PlantKind plant;
  Actuation actuation;
  double gain;
  const char* golden;
};

// Golden hashes (x86-64, IEEE double, no FMA contraction: -ffp-contract=off). The ball's
// angle and the stick's velocity runs re-pinned for issue 18: the hand servo (sim/servo.h)
// became the default of the angle/position and velocity schemes.
const Case kCases[] = {
    {PlantKind::BallBeam, Actuation::Position, 0.05,
     "5a4f23079b5b2686cbf6830df27777f08dfda2bf4b0ec4e7079df2b90c25c93c"},
    {PlantKind::PendulumCartBeam, Actuation::Acceleration, 0.5,
     "c7f7e9fce9fb095014db3cdbd9551a6504baacbbf7abc754db33787813232c09"},
    {PlantKind::StickCart, Actuation::Velocity, 0.2,
     "c269c114b207e479c705ebad38aba47f8309bde8bf57d82fc6a571e56d08c8a5"},
    {PlantKind::ReactionWheel, Actuation::Effort, 0.01,
     "3ca8a93926ae399ed7b23e317d4ca0baea7b37b67b8730ade2ec8d14b4097f86"},
};

TEST(Determinism, ScriptedRunsAreBitIdenticalAndGolden) {
  for (const Case& c : kCases) {
    const std::string a = hashRun(c.plant, c.actuation, c.gain);
    const std::string b = hashRun(c.plant, c.actuation, c.gain);
    EXPECT_EQ(a, b) << plantName(c.plant);
    EXPECT_EQ(a, c.golden) << plantName(c.plant) << " hash " << a;
  }
}

// The papers' ideal schemes (actuator.servo = "ideal") are bit for bit what every angle and
// velocity trial ran before issue 18: the hashes pinned before the servo.
TEST(Determinism, IdealSchemesKeepTheirHashesFromBeforeTheServo) {
  EXPECT_EQ(hashRun(PlantKind::BallBeam, Actuation::Position, 0.05, ServoKind::Ideal),
            "a0fd752cc61dc0bfc2309e063deba40e4dd90d139ef7afd5843a78c2b0598a61");
  EXPECT_EQ(hashRun(PlantKind::StickCart, Actuation::Velocity, 0.2, ServoKind::Ideal),
            "9b118141d754efee7f07d453c7fff0694a982925a382537c4ca77457d807096a");
}

// Model-subject runs with noise are fixed by the seed, and a different seed differs.
TEST(Determinism, ModelSubjectNoiseIsFixedBySeed) {
  const auto run = [](std::uint64_t seed) {
    SimulationSpec spec;
    SubjectModelSpec m;
    m.gains.P[1] = 2.0;
    m.gains.D[1] = 0.15;
    m.reaction_delay = 0.05;
    m.motor_noise = 0.01;
    m.seed = seed;
    spec.model = m;
    Simulation s(makePlant(PlantKind::StickCart), spec);
    data::Sha256 h;
    for (int k = 0; k < 5000; ++k) {
      const StepRecord& r = s.stepModel();
      h.update(r.state.data(), sizeof(double) * r.state.size());
    }
    return h.hex();
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
