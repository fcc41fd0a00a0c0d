// sim/servo.h in the simulator: the driven coordinate's response to a step of the mv against
// the servo's closed forms, and the ideal scheme kept as it was.

#include "sim/servo.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/plant_registry.h"
#include "sim/simulation.h"
#include "sim/spec_error.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

Simulation ballUnder(Actuation a, const ServoSpec& servo, double dt = 1e-3) {
  SimulationSpec spec;
  spec.actuation = a;
  spec.dt = dt;
  spec.mapping.gain = 0.2;
  spec.actuator.servo = servo;
  spec.initial = State::Zero(4);
  spec.initial[0] = 0.05;  // the ball off centre: it moves, the driven see-saw does not care
  return Simulation(makePlant(PlantKind::BallBeam, {}), spec);
}

// Angle control, a step of the target to psi_c = 0.2 rad at t = 0 from rest:
// psi(t) = psi_c (1 - (1 + wn t) e^(-wn t)), psi'(t) = psi_c wn^2 t e^(-wn t), largest at
// t = 1/wn: psi_c wn / e. RK4 at wn dt = 0.1: a global error below (wn dt)^4 / 10 = 1e-5 of
// psi_c (and of psi_c wn for the rate).
TEST(Servo, AngleStepIsCriticallyDamped) {
  const double wn = 100.0, psi_c = 0.2;
  Simulation s = ballUnder(Actuation::Position, {ServoKind::Hand, wn});
  double peak = 0.0;
  for (int k = 0; k < 200; ++k) {
    s.step(1.0);
    const double t = s.time();
    const double e = std::exp(-wn * t);
    ASSERT_NEAR(s.state()[1], psi_c * (1.0 - (1.0 + wn * t) * e), 1e-5 * psi_c) << "t = " << t;
    ASSERT_NEAR(s.state()[3], psi_c * wn * wn * t * e, 1e-5 * psi_c * wn) << "t = " << t;
    peak = std::max(peak, s.state()[3]);
  }
  EXPECT_NEAR(peak, psi_c * wn / std::exp(1.0), 1e-3 * psi_c * wn);
}

// Velocity control, a step of the commanded rate to 0.2 rad/s: psi'(t) = 0.2 (1 - e^(-wn t)),
// psi(t) = 0.2 (t - (1 - e^(-wn t)) / wn).
TEST(Servo, VelocityStepIsFirstOrder) {
  const double wn = 100.0, v = 0.2;
  Simulation s = ballUnder(Actuation::Velocity, {ServoKind::Hand, wn});
  for (int k = 0; k < 200; ++k) {
    s.step(1.0);
    const double t = s.time();
    const double e = std::exp(-wn * t);
    ASSERT_NEAR(s.state()[3], v * (1.0 - e), 1e-6 * v) << "t = " << t;
    ASSERT_NEAR(s.state()[1], v * (t - (1.0 - e) / wn), 1e-6 * v / wn) << "t = " << t;
  }
}

// The ideal schemes are the papers': the angle reached at the end of the first step, the
// velocity set at its start.
TEST(Servo, IdealSchemesFollowTheMvAtOnce) {
  Simulation angle = ballUnder(Actuation::Position, {ServoKind::Ideal, kHandServoWn});
  angle.step(1.0);
  EXPECT_DOUBLE_EQ(angle.state()[1], 0.2);
  Simulation velocity = ballUnder(Actuation::Velocity, {ServoKind::Ideal, kHandServoWn});
  velocity.step(1.0);
  EXPECT_DOUBLE_EQ(velocity.state()[3], 0.2);
}

TEST(Servo, RefusesAServoTheStepCannotResolve) {
  EXPECT_THROW(ballUnder(Actuation::Position, {ServoKind::Hand, 100.0}, 0.05), SpecError);
  EXPECT_THROW(ballUnder(Actuation::Velocity, {ServoKind::Hand, 0.0}), SpecError);
  EXPECT_THROW(ballUnder(Actuation::Velocity, {ServoKind::Hand, NAN}), SpecError);
  // Not used under acceleration control: no check.
  EXPECT_NO_THROW(ballUnder(Actuation::Acceleration, {ServoKind::Hand, 0.0}));
  EXPECT_EQ(parseServo("ideal"), ServoKind::Ideal);
  EXPECT_EQ(servoName(parseServo("hand")), "hand");
  EXPECT_THROW(parseServo("fast"), SpecError);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
