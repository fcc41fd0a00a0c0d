// Simulation::shownAt, the one read of the visual delay: given a frame's presentation time
// it returns the state tau earlier and that state's sim time, never a state not computed yet.
//
// A known history in closed form: the ball on the see-saw under angle control (paper 000
// scheme 1), the see-saw's angle psi driven at constant rate to the commanded angle over
// each step. Commanding u_k = a t_{k+1} makes psi(t_k) = a t_k exactly at every step, and
// the history's linear interpolation between steps is then exact too: psi(t) = a max(t, 0)
// (the history before t = 0 is the initial state, psi = 0).

#include <gtest/gtest.h>

#include "sim/plant_registry.h"
#include "sim/simulation.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double kA = 0.02;       // rad/s, the see-saw's rate (the ball stays near the centre)
constexpr double kTau = 0.0425;   // s, visual delay (not a whole number of steps)
constexpr double kDt = 1e-3;      // s
constexpr int kSteps = 500;       // 0.5 s of history
constexpr int kPsi = 1;           // the see-saw's angle in the ball-beam state
constexpr double kExact = 1e-12;  // rad: the closed form is met to rounding

Simulation ramp(double tau) {
  SimulationSpec spec;
  spec.actuation = Actuation::Position;
  spec.dt = kDt;
  spec.visual_delay = tau;
  spec.visual_interpolation = Interpolation::Linear;
  // The papers' ideal angle scheme: psi equals the commanded ramp at every step, exactly.
  spec.actuator.servo.kind = ServoKind::Ideal;
  spec.initial = State::Zero(4);
  Simulation s(makePlant(PlantKind::BallBeam), spec);
  for (int k = 0; k < kSteps; ++k) s.step(kA * (k + 1) * kDt);  // mapping gain 1: mv = u
  return s;
}

TEST(ShownAt, ShowsTheStateTauBeforeThePresentation) {
  const Simulation s = ramp(kTau);
  ASSERT_NEAR(s.state()[kPsi], kA * s.time(), kExact);  // the closed form holds
  for (const double t_present : {0.1, 0.2003, 0.25, 0.31234, 0.4, 0.5}) {
    const Simulation::Shown shown = s.shownAt(t_present);
    EXPECT_DOUBLE_EQ(shown.t, t_present - kTau) << t_present;
    EXPECT_EQ(shown.t_wanted, shown.t) << t_present;  // not clamped
    EXPECT_NEAR(shown.state[kPsi], kA * (t_present - kTau), kExact) << t_present;
  }
}

TEST(ShownAt, BeforeTimeZeroShowsTheInitialState) {
  const Simulation s = ramp(kTau);
  const Simulation::Shown shown = s.shownAt(0.02);  // 0.02 - tau < 0
  EXPECT_DOUBLE_EQ(shown.t, 0.02 - kTau);
  EXPECT_EQ(shown.state[kPsi], 0.0);
}

// A presentation later than time() + tau would need a state not computed yet: the newest
// state is shown, with its own time (also what a frame after the trial's end shows).
TEST(ShownAt, NoStateFromTheFuture) {
  const Simulation s = ramp(kTau);
  for (const double t_present : {s.time() + kTau + 1e-4, s.time() + 0.3, 10.0}) {
    const Simulation::Shown shown = s.shownAt(t_present);
    EXPECT_EQ(shown.t, s.time()) << t_present;
    EXPECT_DOUBLE_EQ(shown.t_wanted, t_present - kTau) << t_present;  // what it falls short of
    EXPECT_NEAR(shown.state[kPsi], kA * s.time(), kExact) << t_present;
  }
  // Exactly at the limit: the newest state, by the delay.
  EXPECT_NEAR(s.shownAt(s.time() + kTau).t, s.time(), 1e-15);
}

// Without a delay the frame shows the state at its presentation, up to the newest one.
TEST(ShownAt, ZeroDelayShowsThePresentationsOwnState) {
  const Simulation s = ramp(0.0);
  const Simulation::Shown mid = s.shownAt(0.2505);
  EXPECT_DOUBLE_EQ(mid.t, 0.2505);
  EXPECT_NEAR(mid.state[kPsi], kA * 0.2505, kExact);
  EXPECT_EQ(s.shownAt(0.6).t, s.time());
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
