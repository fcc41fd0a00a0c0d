// sim/analysis/argument_count: roots right of a line by the argument principle, against
// polynomials with known roots and against the first-order delay equation's threshold.

#include "sim/analysis/argument_count.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/analysis/characteristic.h"
#include "sim/analysis/multiple_root.h"
#include "sim/plant_registry.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

Polynomial fromRoots(const std::vector<std::complex<double>>& roots) {
  std::vector<std::complex<double>> c{1.0};
  for (const auto& z : roots) {
    std::vector<std::complex<double>> next(c.size() + 1, 0.0);
    for (std::size_t k = 0; k < c.size(); ++k) {
      next[k + 1] += c[k];
      next[k] -= z * c[k];
    }
    c = next;
  }
  std::vector<double> re;
  for (const auto& x : c) re.push_back(x.real());
  return Polynomial(re);
}

TEST(ArgumentCount, PolynomialWithKnownRoots) {
  QuasiPolynomial f;
  f.Q = fromRoots({{1.0, 0.0}, {0.5, 3.0}, {0.5, -3.0}, {-2.0, 0.0}, {-0.1, 40.0}, {-0.1, -40.0}});
  EXPECT_EQ(countRootsRightOf(f, 0.0).right, 3);
  EXPECT_EQ(countRootsRightOf(f, 0.7).right, 1);
  EXPECT_EQ(countRootsRightOf(f, -0.5).right, 5);
  EXPECT_EQ(countRootsRightOf(f, -3.0).right, 6);
}

// lambda + a e^(-lambda tau): stable for a tau < pi/2; a pair crosses at a tau = pi/2, the
// next at 5 pi / 2 (omega tau = 2 pi k + pi/2).
TEST(ArgumentCount, FirstOrderDelayEquationCrossings) {
  const double tau = 0.5;
  const auto f = [&](double atau) {
    QuasiPolynomial q;
    q.Q = Polynomial{0.0, 1.0};
    q.R = Polynomial{atau / tau};
    q.h = tau;
    return q;
  };
  EXPECT_EQ(countRootsRightOf(f(1.5)).right, 0);
  EXPECT_EQ(countRootsRightOf(f(1.6)).right, 2);
  EXPECT_EQ(countRootsRightOf(f(7.8)).right, 2);
  EXPECT_EQ(countRootsRightOf(f(7.9)).right, 4);
  EXPECT_EQ(countRootsRightOf(f(-0.5)).right, 1);  // a < 0: a real positive root
}

// Neutral: lambda (1 + d e^(-lambda h)) + a. With |d| < 1 the count is finite and matches
// the small-delay limit; with |d| >= 1, infinitely many.
TEST(ArgumentCount, NeutralStronglyStableAndNot) {
  QuasiPolynomial f;
  f.Q = Polynomial{1.0, 1.0};  // lambda + 1
  f.R = Polynomial{0.0, 0.3};  // 0.3 lambda e^(-lambda h)
  f.h = 0.2;
  EXPECT_EQ(countRootsRightOf(f).right, 0);
  f.Q = Polynomial{-1.0, 1.0};  // lambda - 1: one real positive root stays
  EXPECT_EQ(countRootsRightOf(f).right, 1);
  f.R = Polynomial{0.0, 1.2};
  EXPECT_EQ(countRootsRightOf(f).right, -1);
}

// A line passing close to a multiple root: five roots within 0.06 of s = -3.22 (model 1.4.2's
// quintuple-root design at tau = 0.1 s) wind the phase by ~5 pi over a tenth of a rad/s. The
// sampling follows the phase rate |f'/f|, so the count is right at distance 0.11 (a fixed step
// once aliased this to 2).
TEST(ArgumentCount, LineNearAMultipleRoot) {
  const auto p = makePlant(PlantKind::BallBeam);
  const auto ch = characteristic(*p, Actuation::Effort).reduced({"Px", "Dx", "Ppsi", "Dpsi"});
  const auto d = maximalMultiplicityDesign(ch, 0.1);
  ASSERT_TRUE(d.has_value());
  const QuasiPolynomial f = closedLoop(ch, d->gains, {DelayKernel{}, 0.1, 0.0});
  EXPECT_EQ(countRootsRightOf(f, d->s + 0.11).right, 0);
  EXPECT_EQ(countRootsRightOf(f, d->s + 2.0).right, 0);
  EXPECT_EQ(countRootsRightOf(f, d->s - 0.11).right, 5);
  EXPECT_EQ(countRootsRightOf(f, d->s - 5.0).right, 5);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
