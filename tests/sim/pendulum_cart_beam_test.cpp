// sim/pendulum_cart_beam: paper 000 model 2.

#include "sim/pendulum_cart_beam.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "sim/plant_registry.h"
#include "tests/sim/plant_checks.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double g = 9.81, m1 = 2.0, m2 = 1.0, l1 = 2.0, m3 = 0.1, l3 = 1.0;

// Paper 000 eq. 32 and 33, typed from the paper.
TEST(PendulumCartBeam, LinearizationIsPaperEquations32And33) {
  const PendulumCartBeam p{PendulumCartBeam::Params{}};
  const LinearPlant lin = p.linearization();
  const double M[3][3] = {{m2 + m3, -l3 * m3 / 2, -l3 * m3 / 2},
                          {-l3 * m3 / 2, (l1 * l1 * m1 + 4 * l3 * l3 * m3) / 12, l3 * l3 * m3 / 3},
                          {-l3 * m3 / 2, l3 * l3 * m3 / 3, l3 * l3 * m3 / 3}};
  const double S[3][3] = {{0, g * (m2 + m3), 0},
                          {g * (m2 + m3), -0.5 * g * l3 * m3, -0.5 * g * l3 * m3},
                          {0, -0.5 * g * l3 * m3, -0.5 * g * l3 * m3}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_DOUBLE_EQ(lin.M0(i, j), M[i][j]) << i << "," << j;
      EXPECT_DOUBLE_EQ(lin.S0(i, j), S[i][j]) << i << "," << j;
    }
  }
  EXPECT_EQ(lin.b[1], -1.0);  // Q* = (0, -Q, 0)
}

// The hand-coded eq. 32-33 are also what the nonlinear Lagrangian gives: our derivation
// (relative pendulum angle, tip at -x for positive tilt) agrees with the paper's signs.
TEST(PendulumCartBeam, LinearizationMatchesNumericJacobian) {
  testing::expectLinearizationMatchesJacobian(PendulumCartBeam{PendulumCartBeam::Params{}});
}

TEST(PendulumCartBeam, LagrangianPiecesAreConsistent) {
  DofVec q(3);
  q << 0.31, -0.12, 0.27;
  testing::expectLagrangianConsistent(PendulumCartBeam{PendulumCartBeam::Params{}}, q);
}

// Paper 000 eq. 22 with psi prescribed: solving rows x and phi of eq. 31 gives
//   xdd = a phi - g psi,   phidd = b phi - psi_dd,
// a = 3 m3 g / (m3 + 4 m2), b = 6 g (m2 + m3) / (l3 (m3 + 4 m2)). The paper prints psi-dot in
// the second line; the mechanics give psi-double-dot (its eq. 25 is right only with psi_dd).
TEST(PendulumCartBeam, PrescribedAngleReducesToEquation22WithPsiDoubleDot) {
  const LinearPlant lin = PendulumCartBeam{PendulumCartBeam::Params{}}.linearization();
  const double a = 3 * m3 * g / (m3 + 4 * m2);
  const double b = 6 * g * (m2 + m3) / (l3 * (m3 + 4 * m2));
  Eigen::Matrix2d Mff;
  Mff << lin.M0(0, 0), lin.M0(0, 2), lin.M0(2, 0), lin.M0(2, 2);
  Eigen::Matrix2d Sff;
  Sff << lin.S0(0, 0), lin.S0(0, 2), lin.S0(2, 0), lin.S0(2, 2);
  const Eigen::Vector2d Mfc(lin.M0(0, 1), lin.M0(2, 1)), Sfc(lin.S0(0, 1), lin.S0(2, 1));
  // (xdd, phidd) = -Mff^-1 (Sff (x, phi) + Sfc psi + Mfc psidd): read off the coefficients.
  const Eigen::Matrix2d dq = -Mff.inverse() * Sff;      // on (x, phi)
  const Eigen::Vector2d dpsi = -Mff.inverse() * Sfc;    // on psi
  const Eigen::Vector2d dpsidd = -Mff.inverse() * Mfc;  // on psi_dd
  EXPECT_NEAR(dq(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(dq(0, 1), a, 1e-12);
  EXPECT_NEAR(dpsi(0), -g, 1e-12);
  EXPECT_NEAR(dpsidd(0), 0.0, 1e-12);
  EXPECT_NEAR(dq(1, 0), 0.0, 1e-12);
  EXPECT_NEAR(dq(1, 1), b, 1e-12);
  EXPECT_NEAR(dpsi(1), 0.0, 1e-12);
  EXPECT_NEAR(dpsidd(1), -1.0, 1e-12);
}

TEST(PendulumCartBeam, FreePlantConservesEnergy) {
  State x0(6);
  x0 << 0.1, 0.02, 2.0, 0.0, 0.0, 0.5;  // pendulum swinging below the beam
  EXPECT_LT(testing::relativeEnergyDrift(makePlant(PlantKind::PendulumCartBeam), x0, 2.0), 1e-9);
}

// With the see-saw held level (angle control, psi = 0) and the pendulum hanging (phi = pi),
// the cart-pendulum oscillates at omega^2 = b (same algebra as eq. 22 with the gravity sign
// flipped): period 2 pi / sqrt(b).
TEST(PendulumCartBeam, HangingPendulumHasTheAnalyticPeriod) {
  const double b = 6 * g * (m2 + m3) / (l3 * (m3 + 4 * m2));
  const double period = 2 * std::numbers::pi / std::sqrt(b);
  testing::expectHangingPeriod(makePlant(PlantKind::PendulumCartBeam, {{"phi_max", 10.0}}), 2,
                               period, Actuation::Position);
}

// Under the ideal velocity scheme a jump of the see-saw's rotation rate keeps the pendulum's
// absolute angular velocity (psi_dot + phi_dot) at the equilibrium: the impulsive update M_ff dqd_f
// = -M_fc dqd_c.
TEST(PendulumCartBeam, VelocityJumpKeepsAbsoluteAngularVelocity) {
  SimulationSpec spec;
  spec.actuation = Actuation::Velocity;
  spec.dt = 1e-6;  // one tiny step: the jump itself, negligible smooth motion
  spec.actuator.servo.kind = ServoKind::Ideal;  // the papers' scheme: the rate jumps
  Simulation s(makePlant(PlantKind::PendulumCartBeam), spec);
  s.step(0.3);  // psi_dot := 0.3 rad/s
  EXPECT_NEAR(s.state()[4], 0.3, 1e-12);
  EXPECT_NEAR(s.state()[4] + s.state()[5], 0.0, 1e-6);
  EXPECT_NEAR(s.state()[3], 0.0, 1e-6);  // x_dot unchanged at x = 0 (eq. 22: no psi_dd in xdd)
}

TEST(PendulumCartBeam, FailurePredicate) {
  const auto p = makePlant(PlantKind::PendulumCartBeam);
  State s = State::Zero(6);
  EXPECT_EQ(p->failure(s), nullptr);
  s[1] = 0.3;
  s[2] = 0.3;  // tilt psi + phi = 0.6 > 30 deg
  EXPECT_STREQ(p->failure(s), "pendulum fell");
  s[2] = -0.3;  // upright in absolute terms, see-saw at 0.3 rad: fine
  EXPECT_EQ(p->failure(s), nullptr);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

// The fused hot-path evaluation equals the Lagrangian pieces it was expanded from.
TEST(PendulumCartBeam, FusedDynamicsEqualsThePieces) {
  const PendulumCartBeam p{PendulumCartBeam::Params{}};
  DofVec q(3), qd(3);
  for (int trial = 0; trial < 20; ++trial) {
    q << 0.3 * std::sin(trial), 0.2 * std::cos(3.0 * trial), 1.7 * std::sin(0.7 * trial);
    qd << 1.1 * std::cos(trial), -0.9 * std::sin(2.0 * trial), 2.3 * std::cos(1.3 * trial);
    DofMat M;
    DofVec F;
    p.dynamics(q, qd, M, F);
    EXPECT_LT((M - p.massMatrix(q)).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((F - p.freeForces(q, qd)).cwiseAbs().maxCoeff(), 1e-13);
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
