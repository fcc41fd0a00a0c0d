// sim/ball_beam: paper 000 model 1.

#include "sim/ball_beam.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/plant_registry.h"
#include "tests/sim/plant_checks.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double g = 9.81;

TEST(BallBeam, DefaultsAreThePapers) {
  const BallBeam p{BallBeam::Params{}};
  EXPECT_EQ(p.parameters().m1, 2.0);  // paper 000 sec. 3.4: m1 = 2 kg, m2 = 1 kg, l1 = 2 m
  EXPECT_EQ(p.parameters().m2, 1.0);
  EXPECT_EQ(p.parameters().l1, 2.0);
  EXPECT_DOUBLE_EQ(p.theta1(), 2.0 * 4.0 / 12.0);  // theta1 = m1 l1^2 / 12
}

// Paper 000 eq. 16, entry by entry: diag(m2, theta1) qdd + [[0, m2 g], [m2 g, 0]] q = (0, -Q).
TEST(BallBeam, LinearizationIsPaperEquation16) {
  const BallBeam p{BallBeam::Params{}};
  const LinearPlant lin = p.linearization();
  const double m2 = 1.0, theta1 = 2.0 / 3.0;
  EXPECT_DOUBLE_EQ(lin.M0(0, 0), m2);
  EXPECT_DOUBLE_EQ(lin.M0(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(lin.M0(1, 0), 0.0);
  EXPECT_DOUBLE_EQ(lin.M0(1, 1), theta1);
  EXPECT_DOUBLE_EQ(lin.S0(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(lin.S0(0, 1), m2 * g);
  EXPECT_DOUBLE_EQ(lin.S0(1, 0), m2 * g);
  EXPECT_DOUBLE_EQ(lin.S0(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(lin.b[0], 0.0);
  EXPECT_DOUBLE_EQ(lin.b[1], -1.0);
}

TEST(BallBeam, LinearizationMatchesNumericJacobian) {
  const BallBeam paper{BallBeam::Params{}};
  testing::expectLinearizationMatchesJacobian(paper);
  BallBeam::Params sphere;
  sphere.rolling = 0.4;
  testing::expectLinearizationMatchesJacobian(BallBeam{sphere});
}

TEST(BallBeam, LagrangianPiecesAreConsistent) {
  DofVec q(2);
  q << 0.37, -0.21;
  testing::expectLagrangianConsistent(BallBeam{BallBeam::Params{}}, q);
}

// Under angle control the ball obeys xdd = -g sin(psi) / (1 + rolling) + x psid^2; with psi
// held (psid = 0) and a point mass this is paper 000 eq. 1 for small psi, exactly
// -g sin(psi) in the nonlinear model.
TEST(BallBeam, AngleControlGivesEquation1) {
  const double psi = 0.01;
  SimulationSpec spec;
  spec.actuation = Actuation::Position;
  spec.initial = State::Zero(4);
  spec.initial[1] = psi;  // already at the commanded angle: no see-saw motion
  Simulation s(makePlant(PlantKind::BallBeam), spec);
  const double T = 0.5;
  for (int k = 0; k < 500; ++k) s.step(psi);  // mapping gain 1: mv = u = psi
  // x(T) = -g sin(psi) T^2 / 2 exactly (constant acceleration; RK4 integrates it exactly).
  EXPECT_NEAR(s.state()[0], -g * std::sin(psi) * T * T / 2, 1e-12);
  EXPECT_NEAR(s.state()[2], -g * std::sin(psi) * T, 1e-12);
}

// The free see-saw with the ball (Q = 0) conserves T + V.
TEST(BallBeam, FreePlantConservesEnergy) {
  State x0(4);
  x0 << 0.2, 0.05, 0.0, 0.1;
  EXPECT_LT(testing::relativeEnergyDrift(makePlant(PlantKind::BallBeam), x0, 2.0), 1e-9);
  EXPECT_LT(
      testing::relativeEnergyDrift(makePlant(PlantKind::BallBeam, {{"rolling", 0.4}}), x0, 2.0),
      1e-9);
}

// The free linear plant has characteristic equation m2 theta1 lambda^4 - m2^2 g^2 = 0:
// lambda = +-Omega and +-i Omega with Omega^4 = m2 g^2 / theta1. Started on the oscillatory
// eigenvector (psi = Omega^2 x / g, at rest) the motion is x(t) = x0 cos(Omega t): after one
// period 2 pi / Omega the ball is back at x0 (the unstable mode, not excited at first order,
// grows only from the nonlinear terms and rounding).
TEST(BallBeam, OscillatoryModeHasTheAnalyticPeriod) {
  const double theta1 = 2.0 / 3.0;
  const double Omega = std::pow(g * g / theta1, 0.25);
  const double period = 2 * std::numbers::pi / Omega;
  const double x0 = 1e-4;
  State init(4);
  init << x0, Omega * Omega * x0 / g, 0.0, 0.0;
  SimulationSpec spec;
  spec.initial = init;
  spec.dt = period / 2000;  // a whole number of steps per period
  Simulation s(makePlant(PlantKind::BallBeam), spec);
  for (int k = 0; k < 2000; ++k) s.step(0.0);
  EXPECT_NEAR(s.state()[0], x0, 1e-3 * x0);
  // Half a period later it is at -x0.
  for (int k = 0; k < 1000; ++k) s.step(0.0);
  EXPECT_NEAR(s.state()[0], -x0, 2e-3 * x0);
}

TEST(BallBeam, FailurePredicate) {
  const auto p = makePlant(PlantKind::BallBeam);
  State s = State::Zero(4);
  EXPECT_EQ(p->failure(s), nullptr);
  s[0] = 1.01;  // beyond l1/2
  EXPECT_STREQ(p->failure(s), "ball left the beam");
  s[0] = 0.0;
  s[1] = 0.6;  // beyond the 30 deg stop
  EXPECT_STREQ(p->failure(s), "see-saw hit its stop");
  // x_max follows an overridden l1, unless given.
  EXPECT_EQ(makePlant(PlantKind::BallBeam, {{"l1", 3.0}})->params()[5].value, 1.5);
  EXPECT_EQ(makePlant(PlantKind::BallBeam, {{"l1", 3.0}, {"x_max", 0.5}})->params()[5].value, 0.5);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
