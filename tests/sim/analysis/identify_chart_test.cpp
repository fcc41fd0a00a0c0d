// An identified controller placed on the stability chart (sim/analysis/identify_chart.h),
// checked against paper 001's closed forms for the stick balanced by a force at its base,
// independent of the spectral code: with x eliminated the delayed PD loop is
//   Delta(lambda) = (m l / 6) lambda^2 - m g + (P + D lambda) e^(-lambda tau)   (eq. 3.1 delayed),
// so P = m g is the saddle-node boundary (eq. 3.2, a real root through 0), the Hopf boundary
// is the D-curve P(w) = (m g + m l w^2 / 6) cos(w tau), D(w) = (m g + m l w^2 / 6) sin(w tau) / w
// (Delta(i w) = 0 solved for P and D), and the critical delay is sqrt(l / 3g) (eq. 5.1, exact
// for the discrete delay).

#include "sim/analysis/identify_chart.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <complex>
#include <map>

#include "sim/spec_error.h"
#include "tests/sim/analysis/identify_cases.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double kM = 0.1, kL = 1.0, kG = 9.81;  // the stick case's plant (m: the default)

struct StickFit {
  TrialSamples trial;
  IdentifyResult result;
};

// An identification result by hand (the chart's input, not the estimator's output): the stick
// case's plant and delays (visual delay 0.02 s), tau_s, P and D.
StickFit stickFit(double tau_s, double P, double D, ControllerForm form = ControllerForm::PD) {
  StickFit f;
  const TrialConfig c = testing::stickTrial(10);
  const ResolvedTrial rt = resolve(c);
  f.trial.plant = rt.plant;
  f.trial.spec = rt.spec;
  IdentifyResult& r = f.result;
  r.model.form = form;
  r.tau_s = tau_s;
  r.tau_total = tau_s + c.visual_delay;
  r.gains = {{"P", "N/rad", P, 0.0, {}, 1, 0, 1.0}, {"D", "N s/rad", D, 0.0, {}, 1, 1, 1.0}};
  return f;
}

std::complex<double> stickDelta(std::complex<double> s, double tau, double P, double D,
                                double A = 0.0, double lag = 0.0) {
  return (kM * kL / 6.0 * s * s - kM * kG) * (1.0 + lag * s) +
         (P + D * s + A * s * s) * std::exp(-s * tau);
}

// The Hopf boundary's w where the D-curve has the given D (or P), by bisection on (lo, hi).
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((f(lo) < 0) == (f(mid) < 0) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
double amp(double w) {
  return kM * kG + kM * kL * w * w / 6.0;
}

TEST(IdentifyChart, StickPointMarginsMatchPaper001ClosedForms) {
  const double tau_s = 0.0607, tau = tau_s + 0.02, P = 1.5, D = 0.22;
  const StickFit f = stickFit(tau_s, P, D);
  std::map<std::string, CriticalDelay> cache;
  PlacementOptions o;
  o.critical_cache = &cache;
  const ChartPlacement p = placeOnChart(f.trial, f.result, o);
  ASSERT_TRUE(p.placed) << p.note;
  EXPECT_DOUBLE_EQ(p.tau_total, tau);
  EXPECT_EQ(p.point.verdict, LoopVerdict::Stable);
  EXPECT_LT(p.point.abscissa, 0.0);
  // The rightmost root is a root of the closed form.
  EXPECT_LT(std::abs(stickDelta(p.point.rightmost, tau, P, D)), 1e-9);
  ASSERT_EQ(p.margins.size(), 2u);
  // P down: the saddle-node boundary P = m g (eq. 3.2).
  EXPECT_NEAR(p.margins[0].boundary_down, kM * kG, 1e-6);
  EXPECT_NEAR(p.margins[0].rel_down, kM * kG / P - 1.0, 1e-6);
  // P up: the Hopf boundary at D = 0.22: the nearest P > 1.5 on the D-curve where D(w) = D
  // (every crossing on (0, pi / tau) found by a scan and bisection).
  const auto dOf = [&](double w) { return amp(w) * std::sin(w * tau) / w - D; };
  double P_hopf = INFINITY;
  for (double w = 0.01; w + 0.01 < M_PI / tau; w += 0.01) {
    if ((dOf(w) < 0) == (dOf(w + 0.01) < 0)) continue;
    const double wc = bisect(dOf, w, w + 0.01);
    const double Pc = amp(wc) * std::cos(wc * tau);
    if (Pc > P) P_hopf = std::min(P_hopf, Pc);
  }
  EXPECT_NEAR(p.margins[0].boundary_up, P_hopf, 1e-5 * P_hopf);
  // D down and up at P = 1.5: the two w of the D-curve with P(w) = P.
  double wmax = 0.0, pmax = 0.0;  // P(w) peaks between 0 and pi / (2 tau)
  for (double w = 0.01; w < M_PI / (2 * tau); w += 0.01) {
    if (amp(w) * std::cos(w * tau) > pmax) pmax = amp(w) * std::cos(w * tau), wmax = w;
  }
  const auto pOf = [&](double w) { return amp(w) * std::cos(w * tau) - P; };
  const double w1 = bisect(pOf, 1e-9, wmax), w2 = bisect(pOf, wmax, M_PI / (2 * tau));
  const double D1 = amp(w1) * std::sin(w1 * tau) / w1, D2 = amp(w2) * std::sin(w2 * tau) / w2;
  EXPECT_NEAR(p.margins[1].boundary_down, std::min(D1, D2), 1e-5 * D);
  EXPECT_NEAR(p.margins[1].boundary_up, std::max(D1, D2), 1e-5 * D);
  // The plant's critical delay for a delayed PD law: sqrt(l / 3 g), eq. 5.1.
  EXPECT_EQ(p.tau_crit_verdict, "critical delay");  // verdictName, as analyze critical-delay
  EXPECT_NEAR(p.tau_crit, std::sqrt(kL / (3 * kG)), 1e-6);
  EXPECT_NEAR(p.delay_ratio, tau / std::sqrt(kL / (3 * kG)), 1e-5);
  // Another trial of the same plant (other gains and delay) takes the remembered tau_crit.
  ASSERT_EQ(cache.size(), 1u);
  const StickFit g = stickFit(0.05, 1.3, 0.2);
  o.margins = false;
  EXPECT_EQ(placeOnChart(g.trial, g.result, o).tau_crit, p.tau_crit);
  EXPECT_EQ(cache.size(), 1u);
}

TEST(IdentifyChart, UnstablePointsAndTheStableFractionOfTheReplicates) {
  const double tau_s = 0.0607, tau = tau_s + 0.02;
  // Below m g: a real root right of the axis (saddle-node side).
  StickFit low = stickFit(tau_s, 0.9, 0.22);
  PlacementOptions o;
  o.critical_delay = false;
  ChartPlacement p = placeOnChart(low.trial, low.result, o);
  EXPECT_EQ(p.point.verdict, LoopVerdict::Unstable);
  EXPECT_GT(p.point.rightmost.real(), 0.0);
  EXPECT_NEAR(p.point.rightmost.imag(), 0.0, 1e-9);
  EXPECT_LT(std::abs(stickDelta(p.point.rightmost, tau, 0.9, 0.22)), 1e-9);
  EXPECT_TRUE(p.margins.empty());  // margins only for a stable point
  // Far beyond the Hopf boundary: an unstable complex pair.
  StickFit high = stickFit(tau_s, 3.0, 0.22);
  p = placeOnChart(high.trial, high.result, o);
  EXPECT_EQ(p.point.verdict, LoopVerdict::Unstable);
  EXPECT_GT(p.point.rightmost.real(), 0.0);
  EXPECT_GT(std::abs(p.point.rightmost.imag()), 1.0);
  EXPECT_LT(std::abs(stickDelta(p.point.rightmost, tau, 3.0, 0.22)), 1e-9);
  // Replicates: 3 stable (P = 1.5, 1.4, 1.6 at D = 0.22), 1 below m g, 1 with a delay past the
  // critical one: 3 of 5.
  StickFit fit = stickFit(tau_s, 1.5, 0.22);
  fit.result.draws = {{tau_s, {1.5, 0.22}, 0.0},
                      {tau_s, {1.4, 0.22}, 0.0},
                      {tau_s, {1.6, 0.22}, 0.0},
                      {tau_s, {0.9, 0.22}, 0.0},
                      {0.2, {1.5, 0.22}, 0.0}};
  o.margins = false;
  p = placeOnChart(fit.trial, fit.result, o);
  EXPECT_EQ(p.replicates, 5);
  EXPECT_DOUBLE_EQ(p.stable_fraction, 0.6);
}

// pd-lag and pda: the loop is the closed form with the lag's (1 + T lambda) on the plant's
// side and A lambda^2 in the law: Delta / closed form is one constant at every lambda.
TEST(IdentifyChart, LagAndAccelerationTermsEnterTheCharacteristicFunction) {
  const double tau_s = 0.03, tau = tau_s + 0.02;
  StickFit lag = stickFit(tau_s, 1.5, 0.22, ControllerForm::PDLag);
  StickFit acc = stickFit(tau_s, 1.5, 0.22, ControllerForm::PDA);
  acc.result.gains.push_back({"A", "(N/rad) s^2", 0.004, 0.0, {}, 1, 2, 1.0});
  const IdentifiedLoop ll = IdentifiedLoop::of(lag.trial, lag.result);
  const IdentifiedLoop la = IdentifiedLoop::of(acc.trial, acc.result);
  const QuasiPolynomial fl = ll.at(tau_s, {1.5, 0.22}, 0.05);
  const QuasiPolynomial fa = la.at(tau_s, {1.5, 0.22, 0.004}, 0.0);
  const std::complex<double> s1(0.3, 2.0), s2(-1.0, 7.5);
  const auto ratio = [&](const QuasiPolynomial& f, std::complex<double> s, double A, double T) {
    return f(s) / stickDelta(s, tau, 1.5, 0.22, A, T);
  };
  EXPECT_LT(std::abs(ratio(fl, s1, 0, 0.05) / ratio(fl, s2, 0, 0.05) - 1.0), 1e-12);
  EXPECT_LT(std::abs(ratio(fa, s1, 0.004, 0) / ratio(fa, s2, 0.004, 0) - 1.0), 1e-12);
  // Without the extra terms, the ratio is not constant: they are really there.
  EXPECT_GT(std::abs(ratio(fl, s1, 0, 0) / ratio(fl, s2, 0, 0) - 1.0), 1e-3);
  EXPECT_GT(std::abs(ratio(fa, s1, 0, 0) / ratio(fa, s2, 0, 0) - 1.0), 1e-3);
}

TEST(IdentifyChart, TheChartGridAgreesWithTheClosedFormBoundaries) {
  const double tau_s = 0.0607, tau = tau_s + 0.02;
  const StickFit f = stickFit(tau_s, 1.5, 0.22);
  const IdentifiedLoop loop = IdentifiedLoop::of(f.trial, f.result);
  const ChartResult c = identifiedChart(loop, f.result, 0, 1, 0.5, 2.5, 0.0, 0.4, 9, 2);
  ASSERT_EQ(c.cells.size(), 81u);
  for (const ChartCell& cell : c.cells) {
    // Stable by the closed forms: P > m g, and D between the D-curve's two values at P (when
    // P is below the curve's peak). Cells within 0.02 of a boundary are not judged.
    const double P = cell.x, D = cell.y;
    if (std::abs(P - kM * kG) < 0.02) continue;
    bool inside = P > kM * kG;
    double lo = 0, hi = 0;
    if (inside) {
      double wmax = 0.0, pmax = 0.0;
      for (double w = 0.01; w < M_PI / (2 * tau); w += 0.01) {
        if (amp(w) * std::cos(w * tau) > pmax) pmax = amp(w) * std::cos(w * tau), wmax = w;
      }
      if (P >= pmax) {
        inside = false;
      } else {
        const auto pOf = [&](double w) { return amp(w) * std::cos(w * tau) - P; };
        const double w1 = bisect(pOf, 1e-9, wmax), w2 = bisect(pOf, wmax, M_PI / (2 * tau));
        lo = amp(w1) * std::sin(w1 * tau) / w1;
        hi = amp(w2) * std::sin(w2 * tau) / w2;
        if (lo > hi) std::swap(lo, hi);
        if (std::abs(D - lo) < 0.02 || std::abs(D - hi) < 0.02) continue;
        inside = D > lo && D < hi;
      }
    }
    EXPECT_EQ(cell.unstable == 0 && !cell.on_boundary, inside)
        << "P " << P << " D " << D << " (D range " << lo << ".." << hi << ")";
  }
}

TEST(IdentifyChart, WhatIsNotPlacedSaysWhy) {
  StickFit f = stickFit(0.06, 1.5, 0.22);
  f.result.quality = IdentifyQuality::TooShort;
  ChartPlacement p = placeOnChart(f.trial, f.result);
  EXPECT_FALSE(p.placed);
  EXPECT_NE(p.note.find("too_short"), std::string::npos) << p.note;
  f = stickFit(0.06, 1.5, 0.22, ControllerForm::PDLag);
  f.trial.spec.actuator.sampling_period = 0.01;
  p = placeOnChart(f.trial, f.result);
  EXPECT_FALSE(p.placed);
  EXPECT_NE(p.note.find("digital control"), std::string::npos) << p.note;
}

// Digital control (paper 003): the stick's phi loop sampled with period T and the total delay
// one period, by hand: with w0^2 = 6 g / l and b = 6 / (m l) (eq. 3.1: phi'' = w0^2 phi - b Q),
// the exact step over T is Phi = [[ch, sh / w0], [w0 sh, ch]], Gamma = -b [(ch - 1) / w0^2,
// sh / w0]; the held Q_i = K x_(i-1), so [x_(i+1); x_i] = [[Phi, Gamma K], [I, 0]] [x_i; x_(i-1)].
// Its spectral radius is the placement's largest multiplier.
TEST(IdentifyChart, DigitalControlIsPlacedByTheSampledMapsSpectralRadius) {
  const double T = 0.04;
  for (const auto& [P, D] : {std::pair{1.5, 0.22}, std::pair{1.2, 0.15}, std::pair{0.9, 0.22}}) {
    StickFit f = stickFit(T - 0.02, P, D);  // + 0.02 s visual delay: one period
    f.trial.spec.actuator.sampling_period = T;
    PlacementOptions o;
    o.margins = false;
    const ChartPlacement p = placeOnChart(f.trial, f.result, o);
    ASSERT_TRUE(p.placed) << p.note;
    EXPECT_NE(p.note.find("1 sampling periods"), std::string::npos) << p.note;
    const double w0 = std::sqrt(6 * kG / kL), b = 6 / (kM * kL);
    const double ch = std::cosh(w0 * T), sh = std::sinh(w0 * T);
    Eigen::Matrix4d G = Eigen::Matrix4d::Zero();
    G.topLeftCorner<2, 2>() << ch, sh / w0, w0 * sh, ch;
    const Eigen::Vector2d Gamma(-b * (ch - 1) / (w0 * w0), -b * sh / w0);
    G.topRightCorner<2, 2>() = Gamma * Eigen::RowVector2d(P, D);
    G.bottomLeftCorner<2, 2>() = Eigen::Matrix2d::Identity();
    const double radius = G.eigenvalues().cwiseAbs().maxCoeff();
    EXPECT_NEAR(std::abs(p.point.rightmost), radius, 1e-9) << "P " << P << " D " << D;
    EXPECT_EQ(p.point.verdict, radius < 1 ? LoopVerdict::Stable : LoopVerdict::Unstable);
    EXPECT_TRUE(std::isnan(p.tau_crit));  // not computed under digital control
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
