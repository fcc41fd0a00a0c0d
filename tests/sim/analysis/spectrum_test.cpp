// sim/analysis/spectrum: rightmost roots by Chebyshev collocation + Newton, against closed
// forms (the Lambert W root of x' = -a x(t - tau)), against the argument principle, and
// against a second, independent construction of the same closed loop (the plant's state
// space with the gamma kernel's lag chain).

#include "sim/analysis/spectrum.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "sim/analysis/argument_count.h"
#include "sim/analysis/eigenvalues.h"
#include "sim/analysis/multiple_root.h"
#include "sim/analysis/state_space.h"
#include "sim/plant_registry.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

using C = std::complex<double>;
constexpr double g = 9.81;

// Principal branch of Lambert's W by Halley's iteration (w e^w = x).
C lambertW0(C x, C w) {
  for (int i = 0; i < 100; ++i) {
    const C ew = std::exp(w);
    const C f = w * ew - x;
    const C step = f / (ew * (w + 1.0) - (w + 2.0) * f / (2.0 * w + 2.0));
    w -= step;
    if (std::abs(step) < 1e-16) break;
  }
  return w;
}

// x'(t) = -a x(t - tau): Delta = lambda + a e^(-lambda tau). Its rightmost root is
// W_0(-a tau) / tau (Shinozaki & Mori, Automatica 42 (2006) 1791), stable iff a tau < pi/2.
TEST(Spectrum, FirstOrderDelayEquationRightmostRootIsLambertW0) {
  for (double atau : {0.2, 1.0, 1.5, 2.0, 5.0}) {
    const double tau = 0.3, a = atau / tau;
    QuasiPolynomial f;
    f.Q = Polynomial{0.0, 1.0};
    f.R = Polynomial{a};
    f.h = tau;
    const Spectrum sp = rightmostRoots(f);
    ASSERT_FALSE(sp.roots.empty());
    // W_0(-1) = -0.3181315052 + 1.3372357014 i (a published constant) checks the solver.
    if (atau == 1.0) {
      const C w = lambertW0(C(-1.0), C(-0.3, 1.3));
      EXPECT_NEAR(w.real(), -0.3181315052047641, 1e-12);
      EXPECT_NEAR(w.imag(), 1.3372357014306895, 1e-12);
    }
    const C start = atau < 1 / std::numbers::e ? C(-0.5, 0.0) : C(-0.3, 1.3);
    const C want = lambertW0(C(-atau), start) / tau;
    EXPECT_NEAR(sp.abscissa, want.real(), 1e-10 * std::abs(want)) << "a tau " << atau;
    EXPECT_NEAR(std::abs(sp.roots[0].lambda.imag()), std::abs(want.imag()), 1e-9 * std::abs(want));
    EXPECT_EQ(sp.unstable, atau < std::numbers::pi / 2 ? 0 : 2) << "a tau " << atau;
    EXPECT_TRUE(sp.certified);
  }
}

// Every listed root is a root to 1e-12 of the terms, and the number of unstable roots is the
// argument principle's, over a grid of the stick's gains at two delays (paper 001 eq. 3.5).
TEST(Spectrum, UnstableCountAgreesWithTheArgumentPrinciple) {
  const auto p = makePlant(PlantKind::StickCart);
  const auto ch = characteristic(*p, Actuation::Effort).reduced({"P", "D"});
  int stable = 0, unstable = 0;
  for (double tau : {0.05, 0.09}) {
    for (int i = 0; i < 12; ++i) {
      for (int j = 0; j < 12; ++j) {
        Gains k;
        k.P[1] = 0.5 + 0.12 * i;
        k.D[1] = 0.01 * j;
        const QuasiPolynomial f = closedLoop(ch, k, {DelayKernel{}, tau, 0.0});
        const Spectrum sp = rightmostRoots(f);
        ASSERT_TRUE(sp.certified);
        EXPECT_EQ(sp.rejected, 0);
        for (const auto& r : sp.roots) EXPECT_LT(r.residual, 1e-12);
        const ArgumentCount c = countRootsRightOf(f, 0.0);
        ASSERT_TRUE(c.valid && !c.on_line);
        EXPECT_EQ(sp.unstable, c.right) << "tau " << tau << " P " << k.P[1] << " D " << k.D[1];
        (sp.unstable == 0 ? stable : unstable)++;
      }
    }
  }
  EXPECT_GT(stable, 10);  // the grid crosses the stability boundary
  EXPECT_GT(unstable, 10);
}

// The gamma kernel closed loop two ways: the roots of the cleared polynomial, and the
// eigenvalues of the plant's state space with the kernel's n+1 lags (the simulator's
// realization, sim/lag_chain.h) on the scalar K x. Both must agree (the stick's drifting base
// adds two zero eigenvalues to the second).
TEST(Spectrum, GammaKernelRootsAreTheLagChainSystemsEigenvalues) {
  const auto p = makePlant(PlantKind::BallBeam);
  const Actuation a = Actuation::Effort;
  const Gains k =
      makeGains(*p, a, {{"Px", -12.1845}, {"Dx", -3.86346}, {"Ppsi", 16.3059}, {"Dpsi", 4.41983}});
  const int n = 3;
  const double tau = 0.05;
  const auto ch = characteristic(*p, a).reduced({"Px", "Dx", "Ppsi", "Dpsi"});
  const Spectrum sp =
      rightmostRoots(closedLoop(ch, k, {DelayKernel{DelayKernel::Kind::Gamma, n}, tau, 0.0}));
  ASSERT_TRUE(sp.certified);
  const StateSpace ss = stateSpace(*p, a);
  const Eigen::RowVectorXd K = feedbackRow(ss, *p, k);
  const int ns = ss.size(), size = ns + n + 1;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(size, size);
  A.topLeftCorner(ns, ns) = ss.A;
  A.block(0, size - 1, ns, 1) = ss.B;  // u = the last lag's output
  const double rate = n / tau;
  A.block(ns, 0, 1, ns) = rate * K;  // z_1' = (n/tau)(K x - z_1)
  for (int j = 0; j <= n; ++j) {
    A(ns + j, ns + j) = -rate;
    if (j > 0) A(ns + j, ns + j - 1) = rate;
  }
  const Eigen::VectorXcd ev = eigenvalues(A);
  ASSERT_EQ(static_cast<int>(sp.roots.size()), size);
  for (int i = 0; i < size; ++i) {
    double best = 1e300;
    for (const auto& r : sp.roots) best = std::min(best, std::abs(r.lambda - ev[i]));
    EXPECT_LT(best, 1e-7 * (1 + std::abs(ev[i]))) << ev[i];
  }
}

// A designed quintuple root (model 1.4.2, tau = 0.08 s) is reported as a cluster of five
// roots whose count the winding number confirms, centred on the design's s.
TEST(Spectrum, MultipleRootIsAVerifiedCluster) {
  const auto p = makePlant(PlantKind::BallBeam);
  const auto ch = characteristic(*p, Actuation::Effort).reduced({"Px", "Ppsi", "Dx", "Dpsi"});
  const auto d = maximalMultiplicityDesign(ch, 0.08);
  ASSERT_TRUE(d.has_value());
  const Spectrum sp = rightmostRoots(closedLoop(ch, d->gains, {DelayKernel{}, 0.08, 0.0}));
  ASSERT_EQ(sp.clusters.size(), 1u);
  EXPECT_TRUE(sp.clusters[0].verified);
  EXPECT_EQ(sp.clusters[0].count, 5);
  // The mean of the split roots cancels the leading eps^(1/5) terms, not the eps^(2/5) ones.
  EXPECT_NEAR(sp.clusters[0].center.real(), d->s, 2e-5 * std::abs(d->s));
  // The split roots stay within eps^(1/5) ~ 1e-3 of s.
  EXPECT_NEAR(sp.abscissa, d->s, 2e-3 * std::abs(d->s));
}

// Model 2.2.2's neutral chain: with |D_phi| > 1 infinitely many unstable roots (paper 000,
// "strong stability"); with |D_phi| < 1 the chain lies at ln|D_phi| / tau.
TEST(Spectrum, NeutralChainIsReported) {
  const auto p = makePlant(PlantKind::PendulumCartBeam);
  const auto ch = characteristic(*p, Actuation::Velocity);
  const auto f = [&](double Dphi) {
    return closedLoop(ch,
                      makeGains(*p, Actuation::Velocity,
                                {{"Px", 0.4}, {"Dx", 0.2}, {"Pphi", 0.5}, {"Dphi", Dphi}}),
                      {DelayKernel{}, 0.01, 0.0});
  };
  const Spectrum strong = rightmostRoots(f(1.5));
  EXPECT_EQ(strong.type, DelayType::Neutral);
  EXPECT_EQ(strong.unstable, -1);
  EXPECT_NEAR(strong.abscissa, std::log(1.5) / 0.01, 1e-9);
  const Spectrum weak = rightmostRoots(f(0.5));
  EXPECT_NEAR(weak.essential, std::log(0.5) / 0.01, 1e-9);
  EXPECT_GE(weak.abscissa, weak.essential);
  for (const auto& r : weak.roots) EXPECT_LT(r.residual, 1e-9);
  EXPECT_EQ(countRootsRightOf(f(1.5)).right, -1);
}

TEST(Spectrum, AdvancedIsNotAnalysed) {
  const auto p = makePlant(PlantKind::PendulumCartBeam);
  const auto ch = characteristic(*p, Actuation::Position);
  const Spectrum sp = rightmostRoots(
      closedLoop(ch, makeGains(*p, Actuation::Position, {{"Px", 0.4}, {"Dphi", 0.35}}),
                 {DelayKernel{}, 0.01, 0.0}));
  EXPECT_EQ(sp.type, DelayType::Advanced);
  EXPECT_EQ(sp.unstable, -1);
  EXPECT_TRUE(sp.roots.empty());
  EXPECT_FALSE(sp.note.empty());
}

// Far from the origin the bound r(sigma) confines every root right of sigma: a chain of
// roots of a retarded equation runs to Re -> -infinity.
TEST(Spectrum, RootRadiusBoundConfinesTheRightRoots) {
  const auto p = makePlant(PlantKind::StickCart);
  const auto ch = characteristic(*p, Actuation::Effort).reduced({"P", "D"});
  Gains k;
  k.P[1] = 1.2;
  k.D[1] = 0.11;
  const QuasiPolynomial f = closedLoop(ch, k, {DelayKernel{}, 0.05, 0.0});
  SpectrumOptions o;
  o.nodes = 60;  // many roots
  const Spectrum sp = rightmostRoots(f, o);
  for (double sigma : {0.0, -20.0, -60.0}) {
    const double r = rootRadiusBound(f, sigma);
    for (const auto& root : sp.roots) {
      if (root.lambda.real() >= sigma) {
        EXPECT_LT(std::abs(root.lambda), r) << sigma;
      }
    }
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
