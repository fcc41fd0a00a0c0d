// Psychometric fits (sim/analysis/psychometric.h, psychometric_bootstrap.h): the functions and
// their inverses by their formulas, exact answers on constructed data (symmetric data put the
// threshold at the centre; data equal to a function give it back with zero deviance),
// recovery of seeded simulated observers within 4 standard deviations from the Fisher
// information, the bootstrap's SD against the Fisher SD, and bad data refused. The grid
// posterior (psychometric_posterior.h): its priors by their formulas, its credible intervals
// against a brute-force posterior on a tiny case, symmetry, and coverage on seeded observers.

#include "sim/analysis/psychometric.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "sim/analysis/psychometric_bootstrap.h"
#include "sim/analysis/psychometric_posterior.h"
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

// Successes k(c + d) + k(c - d) = n at every distance d from c = 0.15 s.
std::vector<StimulusLevel> symmetricData() {
  return {{0.05, 20, 19}, {0.10, 20, 14}, {0.15, 20, 10}, {0.20, 20, 6}, {0.25, 20, 1}};
}

PsychometricOptions decreasingNoLapse() {
  PsychometricOptions o;
  o.decreasing = true;
  o.lapse = {0.0, 0.0};
  return o;
}

TEST(Psychometric, SymmetricDataPutTheThresholdAtTheCentre) {
  // k(c + d) + k(c - d) = n at every distance d from c = 0.15: the logistic's likelihood is
  // symmetric about c, so its maximum is there (guess = lapse = 0 fixed keep the symmetry).
  const std::vector<StimulusLevel> d = symmetricData();
  PsychometricOptions o = decreasingNoLapse();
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

TEST(PsychometricPosterior, PriorsFollowPsignifitsDefaults) {
  // Threshold: flat over the levels [0.1, 0.3], raised-cosine flanks over half the range
  // (0.1): half way down the flank (0.05 beyond) it is (1 + cos(pi / 2)) / 2 = 0.5.
  EXPECT_EQ(thresholdPrior(0.2, 0.1, 0.3), 1.0);
  EXPECT_EQ(thresholdPrior(0.1, 0.1, 0.3), 1.0);
  EXPECT_NEAR(thresholdPrior(0.05, 0.1, 0.3), 0.5, 1e-15);
  EXPECT_NEAR(thresholdPrior(0.35, 0.1, 0.3), 0.5, 1e-15);
  EXPECT_NEAR(thresholdPrior(0.1 - 0.025, 0.1, 0.3), (1 + std::cos(std::numbers::pi / 4)) / 2,
              1e-15);
  EXPECT_EQ(thresholdPrior(-0.001, 0.1, 0.3), 0.0);
  EXPECT_EQ(thresholdPrior(0.401, 0.1, 0.3), 0.0);
  // Width, spacing 0.02 and range 0.2: 0 below 0.02, rising to 1 at 0.04 (0.5 at 0.03), flat
  // to 0.2, falling to 0 at 0.6 (0.5 at 0.4).
  EXPECT_EQ(widthPrior(0.019, 0.02, 0.2), 0.0);
  EXPECT_NEAR(widthPrior(0.03, 0.02, 0.2), 0.5, 1e-15);
  EXPECT_EQ(widthPrior(0.1, 0.02, 0.2), 1.0);
  EXPECT_NEAR(widthPrior(0.4, 0.02, 0.2), 0.5, 1e-15);
  EXPECT_NEAR(widthPrior(0.6, 0.02, 0.2), 0.0, 1e-15);
  EXPECT_EQ(widthPrior(0.61, 0.02, 0.2), 0.0);
  // Lapse and guess: Beta(1, 10), density 10 (1 - x)^9, up to its constant.
  EXPECT_EQ(ratePrior(0.0), 1.0);
  EXPECT_NEAR(ratePrior(0.1), std::pow(0.9, 9), 1e-15);
}

TEST(PsychometricPosterior, ThresholdAndWidthGiveTheShapeBack) {
  for (PsychometricModel m : {PsychometricModel::Logistic, PsychometricModel::Weibull}) {
    for (bool dec : {false, true}) {
      for (double w : {0.03, 0.1, 0.3}) {
        bool ok = false;
        const PsychometricShape s = shapeOfThresholdWidth(m, dec, 0.2, w, &ok);
        EXPECT_TRUE(ok);
        EXPECT_NEAR(thresholdOf(s, 0.5), 0.2, 1e-12) << psychometricModelName(m) << " " << w;
        EXPECT_NEAR(widthOf(s), w, 1e-9 * w) << psychometricModelName(m) << " " << w;
      }
    }
  }
  // A Weibull width beyond its shape's bounds [0.5, 50] is flagged.
  bool ok = true;
  shapeOfThresholdWidth(PsychometricModel::Weibull, false, 0.2, 1e-4, &ok);
  EXPECT_FALSE(ok);
}

// The q-quantile of a marginal given as masses on equally spaced points (trapezoid weights
// already applied), linear within each interval between points.
double bruteQuantile(const std::vector<double>& x, const std::vector<double>& mass, double q) {
  double total = 0;
  for (double m : mass) total += m;
  double cum = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double next = cum + mass[i] / total;
    if (next >= q) {
      if (i == 0) return x[0];
      return x[i - 1] + (x[i] - x[i - 1]) * (q - cum) / (next - cum);
    }
    cum = next;
  }
  return x.back();
}

TEST(PsychometricPosterior, CredibleIntervalsAgreeWithABruteForcePosterior) {
  // Three levels, 10 trials each, a decreasing logistic, lapse in [0, 0.1]: the posterior by
  // the same priors on a brute-force grid (uniform in threshold, width and lapse; 0.05 % of
  // the threshold's support per step) computed here from the formulas, independently of the
  // library's two-stage grid. The library's fine grid has 60 cells over at most the whole
  // threshold support (0.4 s): its midpoint rule and in-cell interpolation err by a small
  // fraction of a cell, so 0.25 of a cell (0.0017 s) bounds the quantiles' error; the width's
  // 97.5 % point lies on a long tail (fine cells of up to 1/50 of a log range): 3 %.
  const std::vector<StimulusLevel> d{{0.0, 10, 9}, {0.1, 10, 5}, {0.2, 10, 1}};
  PsychometricOptions o;
  o.decreasing = true;
  const PsychometricPosterior p = posteriorPsychometric(d, o);

  const int nt = 801, nw = 401, nl = 21;
  const double t0 = -0.1, t1 = 0.3, w0 = 0.1, w1 = 0.6, l1 = 0.1;
  std::vector<double> ts(nt), ws(nw), mt(nt, 0.0), mw(nw, 0.0);
  std::vector<std::pair<double, double>> t75;  // (value, mass) per (t, w)
  const auto trap = [](int i, int n) { return i == 0 || i == n - 1 ? 0.5 : 1.0; };
  std::vector<double> logp;
  double best = -1e300;
  for (int i = 0; i < nt; ++i) ts[i] = t0 + (t1 - t0) * i / (nt - 1);
  for (int j = 0; j < nw; ++j) ws[j] = w0 + (w1 - w0) * j / (nw - 1);
  for (int i = 0; i < nt; ++i) {
    for (int j = 0; j < nw; ++j) {
      for (int k = 0; k < nl; ++k) {
        const double lapse = l1 * k / (nl - 1);
        const double prior =
            thresholdPrior(ts[i], 0.0, 0.2) * widthPrior(ws[j], 0.1, 0.2) * std::pow(1 - lapse, 9);
        double ll = prior > 0 ? std::log(prior) : -1e300;
        const double beta = ws[j] / (2 * std::log(19.0));
        for (const auto& l : d) {
          const double f = 1 / (1 + std::exp((l.x - ts[i]) / beta));  // decreasing
          const double q = std::clamp((1 - lapse) * f, 1e-12, 1 - 1e-12);
          ll += l.k * std::log(q) + (l.n - l.k) * std::log(1 - q);
        }
        logp.push_back(ll);
        best = std::max(best, ll);
      }
    }
  }
  std::size_t c = 0;
  for (int i = 0; i < nt; ++i) {
    for (int j = 0; j < nw; ++j) {
      double m = 0;
      for (int k = 0; k < nl; ++k) m += std::exp(logp[c++] - best) * trap(k, nl);
      m *= trap(i, nt) * trap(j, nw);
      mt[i] += m;
      mw[j] += m;
      t75.emplace_back(ts[i] - ws[j] / (2 * std::log(19.0)) * std::log(3.0), m);
    }
  }
  std::sort(t75.begin(), t75.end());
  std::vector<double> x75, m75;
  for (const auto& [v, m] : t75) {
    x75.push_back(v);
    m75.push_back(m);
  }
  const double cell = 0.4 / 60;
  EXPECT_NEAR(p.threshold50_ci.lo, bruteQuantile(ts, mt, 0.025), 0.25 * cell);
  EXPECT_NEAR(p.threshold50_ci.hi, bruteQuantile(ts, mt, 0.975), 0.25 * cell);
  EXPECT_NEAR(p.threshold50, bruteQuantile(ts, mt, 0.5), 0.25 * cell);
  EXPECT_NEAR(p.threshold75_ci.lo, bruteQuantile(x75, m75, 0.025), 0.25 * cell);
  EXPECT_NEAR(p.threshold75_ci.hi, bruteQuantile(x75, m75, 0.975), 0.25 * cell);
  EXPECT_NEAR(p.threshold75, bruteQuantile(x75, m75, 0.5), 0.25 * cell);
  const double w_hi = bruteQuantile(ws, mw, 0.975);
  EXPECT_NEAR(p.width_ci.hi, w_hi, 0.03 * w_hi);
  EXPECT_NEAR(p.width, bruteQuantile(ws, mw, 0.5), 0.03 * bruteQuantile(ws, mw, 0.5));
  EXPECT_GE(p.lapse_ci.lo, 0.0);
  EXPECT_LE(p.lapse_ci.hi, 0.1);
  // The grid's most probable cell has the threshold inside its interval.
  EXPECT_GT(p.map_threshold50, p.threshold50_ci.lo);
  EXPECT_LT(p.map_threshold50, p.threshold50_ci.hi);
}

TEST(PsychometricPosterior, SymmetricDataGiveASymmetricThresholdPosterior) {
  // The data of SymmetricDataPutTheThresholdAtTheCentre: the likelihood and the threshold
  // prior are symmetric about 0.15 s (guess = lapse = 0 fixed), so is the threshold's
  // marginal: its median is 0.15 s and its interval symmetric about it (to rounding in the
  // grid's edges).
  const std::vector<StimulusLevel> d = symmetricData();
  const PsychometricOptions o = decreasingNoLapse();
  const PsychometricPosterior p = posteriorPsychometric(d, o);
  EXPECT_NEAR(p.threshold50, 0.15, 1e-9);
  EXPECT_NEAR(p.threshold50_ci.lo + p.threshold50_ci.hi, 0.3, 1e-9);
  EXPECT_LT(p.threshold50_ci.lo, 0.14);
  EXPECT_EQ(p.lapse, 0.0);
  EXPECT_EQ(p.lapse_ci.hi, 0.0);
  // Deterministic: nothing random.
  const PsychometricPosterior q = posteriorPsychometric(d, o);
  EXPECT_EQ(q.threshold50_ci.lo, p.threshold50_ci.lo);
  EXPECT_EQ(q.threshold75_ci.hi, p.threshold75_ci.hi);
}

TEST(PsychometricPosterior, CredibleIntervalsCoverSeededObservers) {
  // 100 seeded observers, a decreasing logistic (threshold 0.15 s, beta 0.02 s, lapse 0.02) at
  // 7 levels x 10 trials, and a Weibull one: how many 95 % intervals of the 50 % threshold
  // hold the truth. For intervals with the nominal coverage that count is Binomial(100,
  // 0.95): mean 95, SD 2.2; at least 88 is 3.2 SD below the mean (a correct method falls
  // below it with probability < 0.2 %), and intervals as short as the bootstrap's on a
  // staircase (79 %) would fall below it almost surely (P(X >= 88 | 0.79) < 0.5 %).
  const std::vector<double> xs{0.05, 0.083, 0.117, 0.15, 0.183, 0.217, 0.25};
  for (const PsychometricShape& truth : {shape(PsychometricModel::Logistic, true, 0.15, 0.02),
                                         shape(PsychometricModel::Weibull, true, 0.16, 4.0)}) {
    PsychometricOptions o;
    o.model = truth.model;
    o.decreasing = true;
    int covered50 = 0, covered75 = 0;
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
      const PsychometricPosterior p =
          posteriorPsychometric(observe(truth, 0.0, 0.02, xs, 10, seed), o);
      covered50 += p.threshold50_ci.lo <= thresholdOf(truth, 0.5) &&
                   thresholdOf(truth, 0.5) <= p.threshold50_ci.hi;
      covered75 += p.threshold75_ci.lo <= thresholdOf(truth, 0.75) &&
                   thresholdOf(truth, 0.75) <= p.threshold75_ci.hi;
    }
    EXPECT_GE(covered50, 88) << psychometricModelName(truth.model);
    EXPECT_GE(covered75, 88) << psychometricModelName(truth.model);
  }
}

TEST(PsychometricPosterior, DataThatCannotBeFittedAreRefused) {
  PsychometricOptions o;
  EXPECT_THROW(posteriorPsychometric({{0.1, 10, 5}, {0.1, 4, 2}}, o), SpecError);
  EXPECT_THROW(posteriorPsychometric({}, o), SpecError);
  o.model = PsychometricModel::Weibull;
  EXPECT_THROW(posteriorPsychometric({{-0.1, 10, 5}, {0.2, 4, 2}}, o), SpecError);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
