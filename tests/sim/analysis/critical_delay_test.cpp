// sim/analysis/critical_delay and best_gains: the critical delays the papers derive, from
// the engine's search over all gains (maximal-multiplicity design, verified by counting
// roots), against closed forms:
//   stick, discrete delay:  tau_crit = sqrt(l / (3 g))   (paper 001 eq. 5.1)
//   stick, gamma kernel n = 2: tau_crit = sqrt(2 l / (9 g)) (derived here, not eq. 5.2)
//   ball on the see-saw, torque (model 1.4.2): tau_crit = (24 theta1 / (m2 g^2))^(1/4)
//   reaction wheel, analogue: tau_crit = sqrt(2) / alpha

#include "sim/analysis/critical_delay.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/analysis/argument_count.h"
#include "sim/analysis/spectrum.h"
#include "sim/plant_registry.h"
#include "sim/reaction_wheel_pendulum.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double g = 9.81;

Characteristic reducedFor(PlantKind k, Actuation a, std::vector<std::string> gains,
                          const ParamOverrides& params = {}) {
  const auto p = makePlant(k, params);
  return characteristic(*p, a).reduced(gains);
}

CriticalDelaySpec spec(DelayKernel kernel = {}) {
  CriticalDelaySpec s;
  s.kernel = kernel;
  s.search.random_starts = 2;
  s.search.evaluations = 150;
  return s;
}

// Paper 001 eq. 5.1: the engine maximizes stability over (P, D) for each tau and bisects.
TEST(CriticalDelay, StickDiscreteDelayIsEquation5_1) {
  const double l = 0.3;
  const CriticalDelay c =
      criticalDelay(reducedFor(PlantKind::StickCart, Actuation::Effort, {"P", "D"}), spec());
  ASSERT_EQ(c.verdict, DelayVerdict::Critical);
  EXPECT_EQ(c.method, Method::MaximalMultiplicity);
  EXPECT_NEAR(c.tau_crit, std::sqrt(l / (3 * g)), 1e-6 * std::sqrt(l / (3 * g)));
  EXPECT_TRUE(c.below.dominant);
  EXPECT_LT(c.below.abscissa, 0.0);
  EXPECT_EQ(c.below.unstable, 0);
  EXPECT_GT(c.above.abscissa, 0.0);
}

// Gamma kernel n = 2 (paper 001 eq. 2.3, tau = the weight's mode). Clearing the kernel,
// (lambda + 2/tau)^3 Delta / (lambda^2 - 6 g/l ...) is the degree-5 polynomial of eq. 3.9 with
// a_2 = 8/tau^3 - 36 g/(l tau) (tests/sim/characteristic_test.cpp). P and D set only a_0 and
// a_1, so by Gauss-Lucas every root set has one root with Re >= the rightmost root of the
// fixed polynomial's second derivative, 20 lambda^3 + 12 a_4 lambda^2 + 6 a_3 lambda + 2 a_2.
// That root is 0 exactly when a_2 = 0 (a_3, a_4 > 0 keep the others left):
//   tau_crit = sqrt(2 l / (9 g)) = 0.0824 s for l = 0.3 m,
// where a triple root sits at 0 (a_0 = a_1 = a_2 = 0). Paper 001 eq. 5.2 gives sqrt(2 l/(3 g))
// = 0.143 s, which follows from its misprinted a_2 (the lambda^2 coefficient
// 12 g/(l tau^3) (2 l/(3 g) - tau^2), positive below exactly that tau); with the product
// expanded correctly it does not hold. In the mean delay 3 tau/2 the critical value is
// sqrt(3/2) times the discrete one (not sqrt 2 as the paper's sec. 6 says).
TEST(CriticalDelay, StickGammaTwoIsDerivedNotEquation5_2) {
  const double l = 0.3;
  const double want = std::sqrt(2 * l / (9 * g));
  const Characteristic ch = reducedFor(PlantKind::StickCart, Actuation::Effort, {"P", "D"});
  const CriticalDelay c = criticalDelay(ch, spec({DelayKernel::Kind::Gamma, 2}));
  ASSERT_EQ(c.verdict, DelayVerdict::Critical);
  EXPECT_NEAR(c.tau_crit, want, 1e-6 * want);
  EXPECT_GT(std::abs(c.tau_crit - std::sqrt(2 * l / (3 * g))), 0.05);  // eq. 5.2 is refuted
  // Just below: the design is a proven optimum (Gauss-Lucas bound attained).
  EXPECT_TRUE(c.below.proven);
  EXPECT_LT(c.below.abscissa, 0.0);
  EXPECT_EQ(c.below.unstable, 0);
  // Mean delay ratio to the discrete critical delay.
  EXPECT_NEAR(1.5 * c.tau_crit / std::sqrt(l / (3 * g)), std::sqrt(1.5), 1e-6);
}

// Model 1.4.2 (paper 000 sec. 3.4): four gains make the delayed term any cubic, so the
// optimum is a quintuple root; it reaches 0 where p_0 tau^4 + 24 p_4 = 0 with
// P0 = m2 theta1 lambda^4 - m2^2 g^2: tau_crit = (24 theta1 / (m2 g^2))^(1/4) = 0.6386 s with
// the printed parameters (m1 = 2 kg, l1 = 2 m, theta1 = m1 l1^2/12 = 2/3 kg m^2, m2 = 1 kg).
// The paper reports 0.32 s. That is what l1 = 0.5 m gives (tau_crit grows with sqrt(l1)):
// 0.3193 s. We assert the mechanics of the printed parameters.
TEST(CriticalDelay, BallTorqueModel142) {
  const double theta1 = 2.0 / 3.0, m2 = 1.0;
  const double want = std::pow(24 * theta1 / (m2 * g * g), 0.25);
  const CriticalDelay c = criticalDelay(
      reducedFor(PlantKind::BallBeam, Actuation::Effort, {"Px", "Dx", "Ppsi", "Dpsi"}), spec());
  ASSERT_EQ(c.verdict, DelayVerdict::Critical);
  EXPECT_NEAR(c.tau_crit, want, 1e-6 * want);
  EXPECT_NEAR(want, 0.6386, 1e-4);
  EXPECT_TRUE(c.below.dominant);
  EXPECT_EQ(c.below.unstable, 0);
  const CriticalDelay half = criticalDelay(reducedFor(PlantKind::BallBeam, Actuation::Effort,
                                                      {"Px", "Dx", "Ppsi", "Dpsi"}, {{"l1", 0.5}}),
                                           spec());
  EXPECT_NEAR(half.tau_crit, 0.3193, 1e-4);
}

// Paper 003 (reaction wheel, analogue): three gains span every quadratic, P0 = lambda^3 -
// alpha^2 lambda (the wheel's angle divided out): the quadruple root reaches 0 where
// -3 alpha^2 tau^2 + 6 = 0.
TEST(CriticalDelay, ReactionWheelAnalogue) {
  const auto p = makePlant(PlantKind::ReactionWheel);
  const double alpha = std::sqrt(static_cast<const ReactionWheelPendulum&>(*p).alpha2());
  const CriticalDelay c = criticalDelay(
      characteristic(*p, Actuation::Effort).reduced({"Pphi", "Dphi", "Dpsi"}), spec());
  ASSERT_EQ(c.verdict, DelayVerdict::Critical);
  EXPECT_NEAR(c.tau_crit, std::sqrt(2.0) / alpha, 1e-6 * c.tau_crit);
  // The experimental delay 0.04 s is far inside.
  EXPECT_GT(c.tau_crit, 0.2);
}

// Model 1.1.2: the triple root s = -(2 - sqrt 2)/tau is negative for every tau (paper 000:
// "delay-independently stable").
TEST(CriticalDelay, Model112IsStabilizableForEveryDelay) {
  const CriticalDelay c =
      criticalDelay(reducedFor(PlantKind::BallBeam, Actuation::Position, {"Px", "Dx"}), spec());
  EXPECT_EQ(c.verdict, DelayVerdict::AlwaysStable);
  for (const auto& p : c.scan) {
    EXPECT_NEAR(p.abscissa, -(2 - std::sqrt(2.0)) / p.tau, 1e-9 / p.tau);
    EXPECT_TRUE(p.verified) << p.tau;
  }
}

// The maximal-multiplicity design is locally optimal: a numerical search started from
// perturbations of it never finds a smaller rightmost root.
TEST(BestStability, SearchCannotBeatTheVerifiedDesign) {
  const Characteristic ch =
      reducedFor(PlantKind::BallBeam, Actuation::Effort, {"Px", "Dx", "Ppsi", "Dpsi"});
  const LoopDelay d{DelayKernel{}, 0.3, 0.0};
  SearchOptions o;
  o.random_starts = 3;
  o.evaluations = 200;
  const BestStability b = bestStability(ch, d, o, true);
  EXPECT_EQ(b.method, Method::MaximalMultiplicity);
  EXPECT_TRUE(b.dominant);
  EXPECT_NEAR(b.abscissa, b.design_s, 1e-12);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
