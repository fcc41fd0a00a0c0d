// sim/analysis/quasi_polynomial: the closed loop's characteristic function with the kernel's
// rational part cleared, against the characteristic function it comes from and against
// paper 001 eq. 3.9 (as corrected in tests/sim/characteristic_test.cpp).

#include "sim/analysis/quasi_polynomial.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/plant_registry.h"
#include "tests/sim/stick_gamma_polynomial.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

using C = std::complex<double>;
constexpr double g = 9.81;

const C kPoints[] = {{0.3, 1.7}, {-2.1, 0.4}, {1.2, -3.3}, {-0.5, 8.0}, {4.0, 0.1}};

// Delta = P0 + E c must equal (Q + e^(-lambda h) R) / L for every kernel and dead time.
TEST(QuasiPolynomial, EqualsTheCharacteristicFunctionTimesTheKernelDenominator) {
  const auto p = makePlant(PlantKind::BallBeam);
  const auto ch = characteristic(*p, Actuation::Effort);
  const Gains k =
      makeGains(*p, Actuation::Effort, {{"Px", -12}, {"Dx", -3.8}, {"Ppsi", 16}, {"Dpsi", 4.4}});
  const LoopDelay delays[] = {{DelayKernel{}, 0.08, 0.0},
                              {DelayKernel{}, 0.08, 0.03},
                              {DelayKernel{DelayKernel::Kind::Gamma, 2}, 0.08, 0.0},
                              {DelayKernel{DelayKernel::Kind::Gamma, 5}, 0.08, 0.03},
                              {DelayKernel{}, 0.0, 0.0}};
  for (const auto& d : delays) {
    const QuasiPolynomial f = closedLoop(ch, k, d);
    const Polynomial L = kernelDenominator(d.kernel, d.tau);
    for (C lam : kPoints) {
      const C want = ch(lam, k, d.transform(lam)) * L(lam);
      EXPECT_NEAR(std::abs(f(lam) - want), 0.0, 1e-12 * (std::abs(want) + f.scale(lam)))
          << "kernel " << d.kernel.n << " tau " << d.tau << " dead " << d.dead_time << " at "
          << lam;
    }
  }
}

TEST(QuasiPolynomial, GammaKernelAloneIsAPolynomialAndADeadTimeMakesItRetarded) {
  const auto p = makePlant(PlantKind::StickCart);
  const auto ch = characteristic(*p, Actuation::Effort).reduced({"P", "D"});
  const Gains k = makeGains(*p, Actuation::Effort, {{"P", 1.2}, {"D", 0.11}});
  const QuasiPolynomial poly =
      closedLoop(ch, k, {DelayKernel{DelayKernel::Kind::Gamma, 2}, 0.05, 0.0});
  EXPECT_TRUE(poly.polynomial());
  EXPECT_EQ(poly.Q.degree(), 5);
  const QuasiPolynomial mixed =
      closedLoop(ch, k, {DelayKernel{DelayKernel::Kind::Gamma, 2}, 0.05, 0.02});
  EXPECT_FALSE(mixed.polynomial());
  EXPECT_EQ(mixed.type(), DelayType::Retarded);
  EXPECT_DOUBLE_EQ(mixed.h, 0.02);
}

// Paper 001 eq. 3.9 with the lambda^2 coefficient corrected: the gamma:2 loop's polynomial,
// normalized to a monic one.
TEST(QuasiPolynomial, StickGammaTwoIsCorrectedEquation3_9) {
  const double m = 0.1, l = 0.3, P = 1.2, D = 0.11, t = 0.05;
  const auto p = makePlant(PlantKind::StickCart);
  const auto ch = characteristic(*p, Actuation::Effort).reduced({"P", "D"});
  const QuasiPolynomial f = closedLoop(ch, makeGains(*p, Actuation::Effort, {{"P", P}, {"D", D}}),
                                       {DelayKernel{DelayKernel::Kind::Gamma, 2}, t, 0.0});
  const double lead = f.Q[5];
  const auto want = stickGammaTwoCoefficients(m, l, P, D, t, g);
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(f.Q[j] / lead, want[j], 1e-9 * std::abs(want[j])) << j;
}

TEST(QuasiPolynomial, DerivativesMatchFiniteDifferences) {
  QuasiPolynomial f;
  f.Q = Polynomial{-3.0, 0.5, 2.0, 1.0};
  f.R = Polynomial{1.5, -0.7, 0.2};
  f.h = 0.4;
  for (C z : kPoints) {
    C d[3];
    f.derivatives(z, d);
    const double e = 1e-5;
    const C fd1 = (f(z + e) - f(z - e)) / (2 * e);
    const C fd2 = (f(z + e) - 2.0 * f(z) + f(z - e)) / (e * e);
    EXPECT_NEAR(std::abs(d[0] - f(z)), 0.0, 1e-12 * std::abs(f(z)));
    EXPECT_NEAR(std::abs(d[1] - fd1), 0.0, 1e-6 * (1 + std::abs(fd1)));
    EXPECT_NEAR(std::abs(d[2] - fd2), 0.0, 1e-3 * (1 + std::abs(fd2)));
  }
}

TEST(QuasiPolynomial, ShiftMovesTheRoots) {
  QuasiPolynomial f;
  f.Q = Polynomial{-3.0, 0.5, 2.0, 1.0};
  f.R = Polynomial{1.5, -0.7, 0.2};
  f.h = 0.4;
  const double sigma = -0.8;
  const QuasiPolynomial s = f.shifted(sigma);
  for (C z : kPoints) EXPECT_NEAR(std::abs(s(z) - f(z + sigma)), 0.0, 1e-12 * f.scale(z + sigma));
}

TEST(QuasiPolynomial, TypesAsInPaper000) {
  const auto p = makePlant(PlantKind::PendulumCartBeam);
  const LoopDelay d{DelayKernel{}, 0.01, 0.0};
  const auto angle = characteristic(*p, Actuation::Position);
  const auto velocity = characteristic(*p, Actuation::Velocity);
  const auto all = [&](Actuation a) {
    return makeGains(*p, a, {{"Px", 0.4}, {"Dx", 0.2}, {"Pphi", 0.5}, {"Dphi", 0.35}});
  };
  EXPECT_EQ(closedLoop(angle, all(Actuation::Position), d).type(), DelayType::Advanced);  // eq. 25
  EXPECT_EQ(closedLoop(velocity, all(Actuation::Velocity), d).type(),
            DelayType::Neutral);  // eq. 29
  // Eq. 29's neutral part is D_phi lambda^5 against lambda^5: the ratio is |D_phi|.
  EXPECT_NEAR(closedLoop(velocity, all(Actuation::Velocity), d).neutralRatio(), 0.35, 1e-12);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
