// sim/lag_chain: the gamma kernel w_n of paper 001 eq. 2.3 as n+1 lags.

#include "sim/lag_chain.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/delay_kernel.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

// The kernel's step response is its CDF: for w_n (gamma, shape n+1, rate n/tau) that is
// P(n+1, n t / tau) = 1 - e^-x sum_{i<=n} x^i/i!, x = n t / tau. The chain is stepped exactly
// for piecewise-linear inputs, so a unit step at t = 0 must match to rounding.
TEST(LagChain, StepResponseIsTheGammaCdf) {
  const double tau = 0.05, dt = 1e-3;
  for (int n : {1, 2, 7}) {
    LagChain chain(n, tau, dt, 1);
    State zero = State::Zero(1), one = State::Ones(1);
    chain.reset(zero);
    for (int k = 1; k <= 400; ++k) {
      chain.step(one, one);
      const double x = n * (k * dt) / tau;
      double partial = 0.0, term = 1.0;
      for (int i = 0; i <= n; ++i) {
        if (i > 0) term *= x / i;
        partial += term;
      }
      const double cdf = 1.0 - std::exp(-x) * partial;
      ASSERT_NEAR(chain.output()[0], cdf, 1e-13) << "n " << n << " step " << k;
    }
  }
}

// n = 1 in closed form: w_1(theta) = (1/tau^2) (-theta) e^(theta/tau): CDF 1 - e^-x (1 + x).
TEST(LagChain, FirstOrderKernelInClosedForm) {
  const double tau = 0.1, dt = 1e-3;
  LagChain chain(1, tau, dt, 1);
  chain.reset(State::Zero(1));
  for (int k = 1; k <= 300; ++k) chain.step(State::Ones(1), State::Ones(1));
  const double x = 0.3 / tau;
  EXPECT_NEAR(chain.output()[0], 1.0 - std::exp(-x) * (1 + x), 1e-13);
}

// The impulse response peaks at tau (eq. 2.3: the weight's maximum is at -tau) and has mean
// (n+1) tau / n; a ramp input exercises the exact ramp response: the output of a ramp is the
// ramp delayed by the kernel's mean, once the transient has died (t >> tau).
TEST(LagChain, RampIsDelayedByTheMean) {
  const double tau = 0.05, dt = 1e-3;
  for (int n : {1, 2, 10}) {
    LagChain chain(n, tau, dt, 1);
    chain.reset(State::Zero(1));
    State u0 = State::Zero(1), u1(1);
    const int steps = 2000;
    for (int k = 0; k < steps; ++k) {
      u0[0] = k * dt;
      u1[0] = (k + 1) * dt;
      chain.step(u0, u1);
    }
    const double t = steps * dt;
    EXPECT_NEAR(chain.output()[0], t - kernelMean(DelayKernel{DelayKernel::Kind::Gamma, n}, tau),
                1e-10)
        << "n " << n;
  }
}

// n -> infinity: the kernel tends to the discrete delay (eq. 2.4). The step response at
// t = tau (1 +- 0.3) tends to 0 before tau and 1 after.
TEST(LagChain, LargeOrderApproachesTheDiscreteDelay) {
  const double tau = 0.1, dt = 1e-3;
  double before_prev = 1.0, after_prev = 0.0;
  for (int n : {10, 100, 1000}) {
    LagChain chain(n, tau, dt, 1);
    chain.reset(State::Zero(1));
    double before = 0, after = 0;
    for (int k = 1; k <= 130; ++k) {
      chain.step(State::Ones(1), State::Ones(1));
      if (k == 70) before = chain.output()[0];
      if (k == 130) after = chain.output()[0];
    }
    EXPECT_LT(before, before_prev);
    EXPECT_GT(after, after_prev);
    before_prev = before;
    after_prev = after;
  }
  EXPECT_LT(before_prev, 1e-12);
  EXPECT_GT(after_prev, 1.0 - 1e-12);
}

TEST(LagChain, PoissonTailAgreesWithTheFiniteSum) {
  for (double a : {1e-3, 0.04, 1.0, 7.5, 40.0}) {
    for (int k : {1, 2, 5}) {
      double partial = 0.0, term = std::exp(-a);
      for (int i = 0; i < k; ++i) {
        if (i > 0) term *= a / i;
        partial += term;
      }
      EXPECT_NEAR(poissonTail(k, a), 1.0 - partial, 1e-15 + 1e-12 * (1.0 - partial));
    }
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
