// sim/analysis/dcurves: the generic D-curves against the papers' closed forms (paper 000
// eq. 4-5, 19-21; paper 003 eq. 13-14), and the rightmost root at D-curve points on the
// stability boundary: on the imaginary axis to 1e-9, at the curve's frequency.

#include "sim/analysis/dcurves.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/analysis/spectrum.h"
#include "sim/analysis/stability_chart.h"
#include "sim/plant_registry.h"
#include "sim/reaction_wheel_pendulum.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double g = 9.81;

DCurveSpec specFor(const Plant& p, Actuation a, const Gains& fixed, const char* x, const char* y,
                   double tau, Window w) {
  DCurveSpec s;
  s.x = gainAxis(p, a, x);
  s.y = gainAxis(p, a, y);
  s.fixed = fixed;
  s.ch = characteristic(p, a).reduced(activeGains(p, a, fixed, {s.x, s.y}));
  s.delay = LoopDelay{DelayKernel{}, tau, 0.0};
  s.window = w;
  s.samples = 800;
  return s;
}

// Rightmost root of the loop with the gains of a D-curve point.
Spectrum spectrumAt(const DCurveSpec& s, const DCurvePoint& q) {
  Gains k = s.fixed;
  gainRef(k, s.x) = s.x.scale * q.x;
  gainRef(k, s.y) = s.y.scale * q.y;
  return rightmostRoots(closedLoop(s.ch, k, s.delay));
}

// Model 1.1.2 at tau = 1 s (paper 000 Fig. 3): omega = 0 gives Px = 0 (eq. 4); omega > 0
// gives eq. 5. Its arc for omega tau in (0, pi/2) bounds the stable region together with
// Px = 0, so there the rightmost root is exactly i omega.
TEST(DCurves, Model112IsEquations4And5) {
  const auto p = makePlant(PlantKind::BallBeam);
  const double tau = 1.0;
  const DCurveSpec s =
      specFor(*p, Actuation::Position, Gains{}, "Px", "Dx", tau, {-0.3, 0.3, -0.2, 0.4});
  const auto curves = dCurves(s);
  int zero = 0, checked = 0;
  for (const auto& c : curves) {
    if (c.zero_frequency) {
      ++zero;
      for (const auto& q : c.points) EXPECT_NEAR(q.x, 0.0, 1e-15);  // eq. 4: Px = 0
      continue;
    }
    for (const auto& q : c.points) {
      const double w = q.omega;
      EXPECT_NEAR(q.x, w * w / g * std::cos(w * tau), 1e-12 * (1 + w * w));
      EXPECT_NEAR(q.y, w / g * std::sin(w * tau), 1e-12 * (1 + w));
      if (w * tau > 0.02 && w * tau < std::numbers::pi / 2 - 0.02) {
        const Spectrum sp = spectrumAt(s, q);
        EXPECT_NEAR(sp.abscissa, 0.0, 1e-9) << "omega " << w;
        EXPECT_NEAR(std::abs(sp.roots.front().lambda.imag()), w, 1e-9 * w);
        ++checked;
      }
    }
  }
  EXPECT_EQ(zero, 1);
  EXPECT_GT(checked, 20);
}

// Model 1.4.2 (paper 000 eq. 19-21) in the plane (Px, Dx) with Ppsi, Dpsi fixed.
TEST(DCurves, Model142IsEquations19To21) {
  const auto p = makePlant(PlantKind::BallBeam);
  const double tau = 0.08, m2 = 1.0, theta1 = 2.0 / 3.0, Ppsi = 16.3, Dpsi = 4.42;
  const Gains fixed = makeGains(*p, Actuation::Effort, {{"Ppsi", Ppsi}, {"Dpsi", Dpsi}});
  const DCurveSpec s = specFor(*p, Actuation::Effort, fixed, "Px", "Dx", tau, {-30, 0, -10, 0});
  int n = 0;
  for (const auto& c : dCurves(s)) {
    for (const auto& q : c.points) {
      if (c.zero_frequency) {
        EXPECT_NEAR(q.x, -g * m2, 1e-12);  // eq. 19
        continue;
      }
      const double w = q.omega, k = theta1 * std::pow(w, 4) - m2 * g * g;
      EXPECT_NEAR(q.x, std::cos(w * tau) / g * k - Ppsi * w * w / g, 1e-9 * (1 + std::abs(k)));
      EXPECT_NEAR(q.y, std::sin(w * tau) / (g * w) * k - Dpsi * w * w / g,
                  1e-9 * (1 + std::abs(k)));
      ++n;
    }
  }
  EXPECT_GT(n, 100);
}

// Paper 003 eq. 13-14 (reaction wheel, analogue control, tau = 0.04 s, d_psi = 0.2): the
// D-curve in (p_phi, d_phi); every point shown in the paper's window lies on the boundary of
// the stable loop, so the rightmost root is on the axis.
TEST(DCurves, ReactionWheelIsEquations13And14) {
  const auto p = makePlant(PlantKind::ReactionWheel);
  const auto& rw = static_cast<const ReactionWheelPendulum&>(*p);
  const double tau = 0.04, dpsi = 0.2, a2 = rw.alpha2(), k = rw.k();
  const Gains fixed = makeGains(*p, Actuation::Effort, {{"dpsi", dpsi}});
  const DCurveSpec s = specFor(*p, Actuation::Effort, fixed, "pphi", "dphi", tau, {0, 150, 0, 25});
  int n = 0;
  for (const auto& c : dCurves(s)) {
    ASSERT_FALSE(c.zero_frequency);  // lambda = 0 needs d_psi = 0
    for (const auto& q : c.points) {
      const double w = q.omega;
      EXPECT_NEAR(q.x, (a2 + w * w) * std::cos(tau * w), 1e-9 * (a2 + w * w));
      EXPECT_NEAR(q.y, (a2 + w * w) * (dpsi * k + w * std::sin(tau * w)) / (w * w),
                  1e-9 * (1 + q.y));
      if (q.x >= 0 && q.x <= 150 && q.y >= 0 && q.y <= 25 && n++ % 7 == 0) {
        const Spectrum sp = spectrumAt(s, q);
        EXPECT_NEAR(sp.abscissa, 0.0, 1e-9) << "omega " << w;
        EXPECT_NEAR(std::abs(sp.roots.front().lambda.imag()), w, 1e-9 * w);
      }
    }
  }
  EXPECT_GT(n, 50);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
