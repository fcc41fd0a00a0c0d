// sim/stick_cart: the stick of paper 001.

#include "sim/stick_cart.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/plant_registry.h"
#include "tests/sim/plant_checks.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double g = 9.81, m = 0.1, l = 0.3;

// Paper 001 eq. 2.1.
TEST(StickCart, LinearizationIsPaperEquation2_1) {
  const LinearPlant lin = StickCart{StickCart::Params{}}.linearization();
  EXPECT_DOUBLE_EQ(lin.M0(0, 0), m);
  EXPECT_DOUBLE_EQ(lin.M0(0, 1), 0.5 * m * l);
  EXPECT_DOUBLE_EQ(lin.M0(1, 0), 0.5 * m * l);
  EXPECT_DOUBLE_EQ(lin.M0(1, 1), m * l * l / 3);
  EXPECT_DOUBLE_EQ(lin.S0(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(lin.S0(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(lin.S0(1, 0), 0.0);
  EXPECT_DOUBLE_EQ(lin.S0(1, 1), -0.5 * m * g * l);
  EXPECT_DOUBLE_EQ(lin.b[0], 1.0);
  EXPECT_DOUBLE_EQ(lin.b[1], 0.0);
}

// Eliminating x from eq. 2.1 gives eq. 2.5: phidd = (6 g / l) phi - 6/(m l) Q.
TEST(StickCart, EliminatingTheBaseGivesEquation2_5) {
  const LinearPlant lin = StickCart{StickCart::Params{}}.linearization();
  const DofMat Minv = lin.M0.inverse();
  const DofMat A = -Minv * lin.S0;
  const DofVec B = Minv * lin.b;
  EXPECT_NEAR(A(1, 1), 6 * g / l, 1e-12);
  EXPECT_NEAR(B[1], -6 / (m * l), 1e-12);
}

TEST(StickCart, LinearizationMatchesNumericJacobian) {
  testing::expectLinearizationMatchesJacobian(StickCart{StickCart::Params{}});
}

TEST(StickCart, LagrangianPiecesAreConsistent) {
  DofVec q(2);
  q << 0.4, 0.7;
  testing::expectLagrangianConsistent(StickCart{StickCart::Params{}}, q);
}

TEST(StickCart, FreePlantConservesEnergy) {
  State x0(4);
  x0 << 0.0, 2.5, 0.1, 0.0;  // released at 2.5 rad: a large swing through the bottom
  EXPECT_LT(testing::relativeEnergyDrift(makePlant(PlantKind::StickCart), x0, 3.0), 1e-9);
}

// Hanging from a free massless base, the stick swings about its centre of mass, which stays
// put horizontally: phidd = -(6 g / l) phi, period 2 pi sqrt(l / (6 g)).
TEST(StickCart, HangingStickHasTheAnalyticPeriod) {
  const double period = 2 * std::numbers::pi * std::sqrt(l / (6 * g));
  testing::expectHangingPeriod(makePlant(PlantKind::StickCart), 1, period);
}

// Under acceleration control the base follows xdd = mv exactly and the stick obeys
// (l/2) cos(phi) xdd + (l^2/3) phidd = (g l/2) sin(phi).
TEST(StickCart, AccelerationControlDrivesTheBase) {
  SimulationSpec spec;
  spec.actuation = Actuation::Acceleration;
  spec.dt = 1e-3;
  Simulation s(makePlant(PlantKind::StickCart), spec);
  for (int k = 0; k < 100; ++k) s.step(0.5);  // 0.5 m/s^2 for 0.1 s
  EXPECT_NEAR(s.state()[0], 0.5 * 0.5 * 0.01, 1e-12);
  EXPECT_NEAR(s.state()[2], 0.05, 1e-12);
  EXPECT_LT(s.state()[1], 0.0);  // pushing the base forward tips the stick back
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
