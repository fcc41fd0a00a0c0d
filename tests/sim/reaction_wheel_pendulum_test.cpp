// sim/reaction_wheel_pendulum: paper 003.

#include "sim/reaction_wheel_pendulum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/gains.h"
#include "sim/plant_registry.h"
#include "tests/sim/plant_checks.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double g = 9.81, l = 0.3, L = 0.2015, J_A = 0.033, J_d = 0.0044546, m = 0.64, m_d = 0.23;

// Paper 003 eq. 1-2: (l^2 m_d + J_A) phidd - g (L m + l m_d) phi = -Q, J_d psidd = Q.
TEST(ReactionWheelPendulum, LinearizationIsPaperEquations1And2) {
  const LinearPlant lin = ReactionWheelPendulum{ReactionWheelPendulum::Params{}}.linearization();
  EXPECT_DOUBLE_EQ(lin.M0(0, 0), l * l * m_d + J_A);
  EXPECT_DOUBLE_EQ(lin.M0(1, 1), J_d);
  EXPECT_DOUBLE_EQ(lin.M0(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(lin.S0(0, 0), -g * (L * m + l * m_d));
  EXPECT_DOUBLE_EQ(lin.S0(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(lin.b[0], -1.0);
  EXPECT_DOUBLE_EQ(lin.b[1], 1.0);
}

// Paper 003 eq. 5: alpha^2 (printed a) and k.
TEST(ReactionWheelPendulum, DerivedConstantsAreEquation5) {
  const ReactionWheelPendulum p{ReactionWheelPendulum::Params{}};
  EXPECT_DOUBLE_EQ(p.alpha2(), g * (L * m + l * m_d) / (l * l * m_d + J_A));
  EXPECT_DOUBLE_EQ(p.k(), (l * l * m_d + J_A) / J_d);
}

TEST(ReactionWheelPendulum, LinearizationMatchesNumericJacobian) {
  testing::expectLinearizationMatchesJacobian(
      ReactionWheelPendulum{ReactionWheelPendulum::Params{}});
}

TEST(ReactionWheelPendulum, FreePlantConservesEnergy) {
  State x0(4);
  x0 << 2.0, 0.0, 0.0, 3.0;
  EXPECT_LT(testing::relativeEnergyDrift(makePlant(PlantKind::ReactionWheel), x0, 3.0), 1e-9);
}

// Hanging, the body swings at omega^2 = alpha^2.
TEST(ReactionWheelPendulum, HangingPendulumHasTheAnalyticPeriod) {
  const ReactionWheelPendulum p{ReactionWheelPendulum::Params{}};
  const double period = 2 * std::numbers::pi / std::sqrt(p.alpha2());
  testing::expectHangingPeriod(makePlant(PlantKind::ReactionWheel), 0, period, Actuation::Effort,
                               false);
}

// The scaled gains of paper 003 eq. 6-7 are the physical ones divided by l^2 m_d + J_A.
TEST(ReactionWheelPendulum, ScaledGainsAreEquations6And7) {
  const auto p = makePlant(PlantKind::ReactionWheel);
  const double inertia = l * l * m_d + J_A;
  const Gains a =
      makeGains(*p, Actuation::Effort, {{"pphi", 79.3}, {"dphi", 12.96}, {"dpsi", 0.2}});
  EXPECT_DOUBLE_EQ(a.P[0], 79.3 * inertia);
  EXPECT_DOUBLE_EQ(a.D[0], 12.96 * inertia);
  EXPECT_DOUBLE_EQ(a.D[1], 0.2 * inertia);
  EXPECT_THROW(makeGains(*p, Actuation::Effort, {{"pphi", 1.0}, {"Pphi", 2.0}}),
               std::invalid_argument);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
