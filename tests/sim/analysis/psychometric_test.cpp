// Psychometric fits (sim/analysis/psychometric.h, psychometric_bootstrap.h): the functions and
// their inverses by their formulas, exact answers on constructed data (symmetric data put the
// threshold at the centre; data equal to a function give it back with zero deviance),
// recovery of seeded simulated observers within 4 standard deviations from the Fisher
// information, the bootstrap's SD against the Fisher SD, and bad data refused.

#include "sim/analysis/psychometric.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "sim/analysis/psychometric_bootstrap.h"
#include "sim/spec_error.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

PsychometricShape shape(PsychometricModel m, bool decreasing, double alpha, double beta) {
  PsychometricShape s;
  s.model = m;
  s.decreasing = decreasing;
  s.alpha = alpha;
  s.beta = beta;
  return s;
}

// Binomial outcomes at the levels xs, n each, from the true function (seeded).
std::vector<StimulusLevel> observe(const PsychometricShape& s, double guess, double lapse,
                                   const std::vector<double>& xs, int n, std::uint64_t seed) {
  std::vector<StimulusLevel> d;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double p = successProbability(s, guess, lapse, xs[i]);
    d.push_back({xs[i], n, binomialDraw(n, p, seed, i)});
  }
  return d;
}

// The asymptotic SD of the threshold at F = p from the Fisher information of the design
// (alpha, beta and, if `with_lapse`, the lapse fitted): I = sum n_i g_i g_i' / (P_i (1 - P_i)),
// g_i = dP_i/dtheta by central differences; var = h' I^-1 h with h = dthreshold/dtheta.
double fisherSd(const PsychometricShape& s, double guess, double lapse,
                const std::vector<double>& xs, int n, bool with_lapse, double p) {
  const int k = with_lapse ? 3 : 2;
  const auto P = [&](const Eigen::Vector3d& th, double x) {
    PsychometricShape t = s;
    t.alpha = th[0];
    t.beta = th[1];
    return successProbability(t, guess, th[2], x);
  };
  const auto T = [&](const Eigen::Vector3d& th) {
    PsychometricShape t = s;
    t.alpha = th[0];
    t.beta = th[1];
    return thresholdOf(t, p);
  };
  const Eigen::Vector3d th0(s.alpha, s.beta, lapse);
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(k, k);
  Eigen::VectorXd h(k);
  for (int j = 0; j < k; ++j) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[j] = 1e-6 * std::max(1.0, std::abs(th0[j]));
    h[j] = (T(th0 + e) - T(th0 - e)) / (2 * e[j]);
  }
  for (double x : xs) {
    Eigen::VectorXd g(k);
    for (int j = 0; j < k; ++j) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[j] = 1e-6 * std::max(1.0, std::abs(th0[j]));
      g[j] = (P(th0 + e, x) - P(th0 - e, x)) / (2 * e[j]);
    }
    const double q = P(th0, x);
    info += n * g * g.transpose() / (q * (1 - q));
  }
  return std::sqrt(h.dot(info.inverse() * h));
}

TEST(Psychometric, FunctionsAndTheirInversesFollowTheirFormulas) {
  const PsychometricShape lg = shape(PsychometricModel::Logistic, false, 0.2, 0.03);
  EXPECT_DOUBLE_EQ(psychometricF(lg, 0.2), 0.5);
  EXPECT_NEAR(psychometricF(lg, 0.23), 1 / (1 + std::exp(-1.0)), 1e-15);
  // The logistic's 5-95 % width is 2 ln 19 beta.
  EXPECT_NEAR(widthOf(lg), 2 * std::log(19.0) * 0.03, 1e-14);
  EXPECT_NEAR(thresholdOf(lg, 0.75), 0.2 + 0.03 * std::log(3.0), 1e-15);
  const PsychometricShape wb = shape(PsychometricModel::Weibull, false, 0.2, 3.0);
  EXPECT_NEAR(psychometricF(wb, 0.2), 1 - std::exp(-1.0), 1e-15);
  EXPECT_EQ(psychometricF(wb, 0.0), 0.0);
  EXPECT_NEAR(thresholdOf(wb, 0.5), 0.2 * std::pow(std::log(2.0), 1 / 3.0), 1e-15);
  for (const PsychometricShape& s : {lg, wb}) {
    PsychometricShape d = s;
    d.decreasing = true;
    for (double x : {0.05, 0.17, 0.31}) {
      EXPECT_NEAR(psychometricF(d, x), 1 - psychometricF(s, x), 1e-15);
      EXPECT_NEAR(psychometricF(s, thresholdOf(s, 0.3)), 0.3, 1e-12);
      EXPECT_NEAR(psychometricF(d, thresholdOf(d, 0.3)), 0.3, 1e-12);
    }
    // Decreasing: the 75 % point lies on the easy (smaller x) side of the 50 % point.
    EXPECT_LT(thresholdOf(d, 0.75), thresholdOf(d, 0.5));
    EXPECT_NEAR(widthOf(d), widthOf(s), 1e-14);
  }
  EXPECT_NEAR(successProbability(lg, 0.1, 0.05, 0.2), 0.1 + 0.85 * 0.5, 1e-15);
}

TEST(Psychometric, SymmetricDataPutTheThresholdAtTheCentre) {
  // k(c + d) + k(c - d) = n at every distance d from c = 0.15: the logistic's likelihood is
  // symmetric about c, so its maximum is there (guess = lapse = 0 fixed keep the symmetry).
  const std::vector<StimulusLevel> d{
      {0.05, 20, 19}, {0.10, 20, 14}, {0.15, 20, 10}, {0.20, 20, 6}, {0.25, 20, 1}};
  PsychometricOptions o;
  o.decreasing = true;
  o.lapse = {0.0, 0.0};
  const PsychometricFit f = fitPsychometric(d, o);
  EXPECT_NEAR(f.threshold50, 0.15, 1e-7);
  EXPECT_FALSE(f.at_bound) << f.bound_note;
  // The mirrored data, increasing: the same centre and width.
  std::vector<StimulusLevel> m;
  for (const auto& l : d) m.push_back({0.3 - l.x, l.n, l.k});
  o.decreasing = false;
  const PsychometricFit g = fitPsychometric(m, o);
  EXPECT_NEAR(g.threshold50, 0.15, 1e-7);
  EXPECT_NEAR(g.width, f.width, 1e-6 * f.width);
  EXPECT_NEAR(g.log_likelihood, f.log_likelihood, 1e-9);
}

TEST(Psychometric, DataEqualToAFunctionGiveItBackWithZeroDeviance) {
  // Levels placed where a logistic (alpha 0.12 s, beta 0.02 s, decreasing, lapse 0.05) gives
  // P = k / 100 exactly: the maximum-likelihood fit is that function, and equals the
  // saturated model.
  const PsychometricShape truth = shape(PsychometricModel::Logistic, true, 0.12, 0.02);
  const double lapse = 0.05;
  std::vector<StimulusLevel> d;
  for (int k : {90, 80, 60, 40, 20, 10, 3}) {
    const double f = (k / 100.0) / (1 - lapse);  // F at the level
    d.push_back({thresholdOf(truth, f), 100, k});
  }
  PsychometricOptions o;
  o.decreasing = true;
  const PsychometricFit fit = fitPsychometric(d, o);
  EXPECT_NEAR(fit.shape.alpha, 0.12, 1e-5);
  EXPECT_NEAR(fit.shape.beta, 0.02, 1e-5);
  EXPECT_NEAR(fit.lapse, 0.05, 1e-4);
  EXPECT_NEAR(fit.deviance, 0.0, 1e-7);
  EXPECT_NEAR(fit.threshold75, thresholdOf(truth, 0.75), 1e-5);
}

TEST(Psychometric, SeededObserversAreRecoveredWithinFourFisherSds) {
  // A decreasing logistic observer (threshold 0.15 s, width 0.118 s, lapse 0.03) at 7
  // levels x 40 trials, and a Weibull one; lapse fitted in [0, 0.1]. 4 SD: a consistent
  // estimator misses on about 1 seed in 16,000.
  const std::vector<double> xs{0.05, 0.083, 0.117, 0.15, 0.183, 0.217, 0.25};
  for (const PsychometricShape& truth : {shape(PsychometricModel::Logistic, true, 0.15, 0.02),
                                         shape(PsychometricModel::Weibull, true, 0.16, 4.0)}) {
    const double lapse = 0.03;
    const double sd50 = fisherSd(truth, 0.0, lapse, xs, 40, true, 0.5);
    const double sd75 = fisherSd(truth, 0.0, lapse, xs, 40, true, 0.75);
    EXPECT_LT(sd50, 0.02);  // the design is informative
    PsychometricOptions o;
    o.model = truth.model;
    o.decreasing = true;
    for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
      const PsychometricFit f = fitPsychometric(observe(truth, 0.0, lapse, xs, 40, seed), o);
      EXPECT_NEAR(f.threshold50, thresholdOf(truth, 0.5), 4 * sd50)
          << psychometricModelName(truth.model) << " seed " << seed;
      EXPECT_NEAR(f.threshold75, thresholdOf(truth, 0.75), 4 * sd75)
          << psychometricModelName(truth.model) << " seed " << seed;
      EXPECT_GE(f.lapse, 0.0);
      EXPECT_LE(f.lapse, 0.1);
    }
  }
}

TEST(Psychometric, BootstrapSdAgreesWithTheFisherSdAndIsSeeded) {
  // Many trials, lapse fixed: the threshold is nearly normal, its SD the Fisher SD. With 400
  // replicates the SD is estimated to about 1/sqrt(800) = 3.5 %: within 20 % is 5 such SDs.
  const PsychometricShape truth = shape(PsychometricModel::Logistic, true, 0.15, 0.02);
  const std::vector<double> xs{0.09, 0.12, 0.15, 0.18, 0.21};
  PsychometricOptions o;
  o.decreasing = true;
  o.lapse = {0.0, 0.0};
  const auto data = observe(truth, 0.0, 0.0, xs, 200, 11);
  const PsychometricFit f = fitPsychometric(data, o);
  PsychometricBootstrapOptions b;
  b.replicates = 400;
  b.seed = 7;
  const PsychometricBootstrap one = bootstrapPsychometric(data, o, f, b);
  const double fisher = fisherSd(f.shape, 0.0, 0.0, xs, 200, false, 0.5);
  EXPECT_NEAR(one.threshold50_sd / fisher, 1.0, 0.2) << one.threshold50_sd << " " << fisher;
  // The percentile interval is about +-1.96 SD around the estimate.
  EXPECT_NEAR(one.threshold50.hi - one.threshold50.lo, 2 * 1.96 * fisher, 0.25 * 2 * 1.96 * fisher);
  EXPECT_LT(one.threshold50.lo, f.threshold50);
  EXPECT_GT(one.threshold50.hi, f.threshold50);
  EXPECT_GE(one.deviance_p, 0.0);
  EXPECT_LE(one.deviance_p, 1.0);
  // The same replicates on two threads.
  b.threads = 2;
  const PsychometricBootstrap two = bootstrapPsychometric(data, o, f, b);
  EXPECT_EQ(two.threshold50_draws, one.threshold50_draws);
  EXPECT_EQ(two.threshold75.lo, one.threshold75.lo);
  b.seed = 8;
  EXPECT_NE(bootstrapPsychometric(data, o, f, b).threshold50_draws, one.threshold50_draws);
}

TEST(Psychometric, StepDataEndAtTheSteepestWidthBetweenTheLevels) {
  // Every trial up to 0.1 s succeeds, every one from 0.12 s fails: the likelihood grows as
  // the function steepens, so the fit ends at the steepest bound, threshold between them.
  const std::vector<StimulusLevel> d{
      {0.06, 5, 5}, {0.08, 5, 5}, {0.10, 5, 5}, {0.12, 5, 0}, {0.14, 5, 0}};
  PsychometricOptions o;
  o.decreasing = true;
  const PsychometricFit f = fitPsychometric(d, o);
  EXPECT_TRUE(f.at_bound);
  EXPECT_NE(f.bound_note.find("steepest"), std::string::npos) << f.bound_note;
  EXPECT_GT(f.threshold50, 0.10);
  EXPECT_LT(f.threshold50, 0.12);
  EXPECT_NEAR(f.width, 0.02, 1e-3 * 0.02);  // the levels' spacing
}

TEST(Psychometric, DataThatCannotBeFittedAreRefused) {
  PsychometricOptions o;
  EXPECT_THROW(fitPsychometric({{0.1, 10, 5}, {0.1, 4, 2}}, o), SpecError);  // one level
  EXPECT_THROW(fitPsychometric({}, o), SpecError);
  EXPECT_THROW(fitPsychometric({{0.1, 10, 11}, {0.2, 4, 2}}, o), SpecError);
  o.model = PsychometricModel::Weibull;
  EXPECT_THROW(fitPsychometric({{-0.1, 10, 5}, {0.2, 4, 2}}, o), SpecError);
  o.model = PsychometricModel::Logistic;
  o.lapse = {0.2, 0.1};
  EXPECT_THROW(fitPsychometric({{0.1, 10, 5}, {0.2, 4, 2}}, o), SpecError);
  EXPECT_THROW(parsePsychometricModel("probit"), SpecError);
  EXPECT_EQ(parsePsychometricModel("weibull"), PsychometricModel::Weibull);
  const auto pooled =
      poolLevels({{0.2, true}, {0.1, false}, {0.2, false}, {0.1, true}, {0.1, true}});
  ASSERT_EQ(pooled.size(), 2u);
  EXPECT_EQ(pooled[0].x, 0.1);
  EXPECT_EQ(pooled[0].n, 3);
  EXPECT_EQ(pooled[0].k, 2);
  EXPECT_EQ(pooled[1].n, 2);
  EXPECT_EQ(pooled[1].k, 1);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
