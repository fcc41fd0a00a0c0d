// The ex-Gaussian (sim/analysis/ex_gaussian.h): its density integrates to 1 and has the law's
// mean; the maximum-likelihood fit recovers known (mu, sigma, tau) from seeded samples
// (protocols/reaction.h draws them) and finds a likelihood at least that of the truth.

#include "sim/analysis/ex_gaussian.h"

#include <gtest/gtest.h>

#include <cmath>

#include "protocols/reaction.h"
#include "sim/rng.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

TEST(ExGaussian, DensityIntegratesToOneWithTheLawsMean) {
  const double mu = 0.25, sigma = 0.03, tau = 0.08, h = 1e-4;
  double mass = 0, mean = 0;
  for (double x = -0.5; x < 3.0; x += h) {
    const double d = std::exp(exGaussianLogPdf(x + 0.5 * h, mu, sigma, tau)) * h;
    mass += d;
    mean += (x + 0.5 * h) * d;
  }
  EXPECT_NEAR(mass, 1.0, 1e-6);
  EXPECT_NEAR(mean, mu + tau, 1e-6);
  // Far in the left tail the log density stays finite (log Phi's asymptotic branch).
  EXPECT_TRUE(std::isfinite(exGaussianLogPdf(-5.0, mu, sigma, tau)));
}

// n = 2000 per case. Tolerances: 5 asymptotic standard errors, sqrt(diag(I^-1) / n) with the
// Fisher information I per observation computed independently (a finite-difference Hessian of
// the log-likelihood of 20,000 draws, in Python): SE(mu, sigma, tau) = 1.8, 1.4, 2.5 ms for
// the first case and 3.1, 2.5, 4.4 ms for the second.
TEST(ExGaussian, MaximumLikelihoodRecoversKnownParameters) {
  struct Case {
    double mu, sigma, tau, tol_mu, tol_sigma, tol_tau;
  };
  for (const Case c : {Case{0.25, 0.03, 0.08, 0.0095, 0.0075, 0.0125},
                       Case{0.40, 0.05, 0.15, 0.016, 0.013, 0.023}}) {
    sim::Rng rng(20261218);
    std::vector<double> x(2000);
    for (double& v : x) v = protocols::sampleExGaussian(c.mu, c.sigma, c.tau, rng);
    const RtSummary s = summarizeRt(x);
    ASSERT_TRUE(s.fit.ok);
    EXPECT_NEAR(s.fit.mu, c.mu, c.tol_mu);
    EXPECT_NEAR(s.fit.sigma, c.sigma, c.tol_sigma);
    EXPECT_NEAR(s.fit.tau, c.tau, c.tol_tau);
    EXPECT_GE(s.fit.log_likelihood, exGaussianLogLikelihood(x, c.mu, c.sigma, c.tau));
    EXPECT_NEAR(s.mean, c.mu + c.tau, 5 * std::hypot(c.sigma, c.tau) / std::sqrt(2000.0));
    std::printf("ex-Gaussian fit, n = 2000: mu %.4f (%.4f), sigma %.4f (%.4f), tau %.4f (%.4f) s\n",
                s.fit.mu, c.mu, s.fit.sigma, c.sigma, s.fit.tau, c.tau);
  }
}

TEST(ExGaussian, SummaryOfFewValues) {
  const RtSummary s = summarizeRt({0.3, 0.2});
  EXPECT_EQ(s.n, 2);
  EXPECT_DOUBLE_EQ(s.median, 0.25);
  EXPECT_NEAR(s.sd, std::sqrt(0.005), 1e-15);
  EXPECT_FALSE(s.fit.ok);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
