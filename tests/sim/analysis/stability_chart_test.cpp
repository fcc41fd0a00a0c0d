// sim/analysis/stability_chart: grids of rightmost roots and unstable-root counts, against
// the stick's exact boundary P = m g (paper 001 eq. 3.2: a real root crosses at 0) and the
// argument principle, the digital chart against single maps, and independence of threads.

#include "sim/analysis/stability_chart.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/analysis/argument_count.h"
#include "sim/analysis/sampled_map.h"
#include "sim/analysis/state_space.h"
#include "sim/plant_registry.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double g = 9.81;

ChartSpec stickChart(const Plant& p, int n, double tau) {
  ChartSpec s;
  s.plant = &p;
  s.actuation = Actuation::Effort;
  s.ch = characteristic(p, Actuation::Effort);
  s.x = {gainAxis(p, Actuation::Effort, "P"), 0.75, 1.75, n};
  s.y = {gainAxis(p, Actuation::Effort, "D"), 0.0, 0.2, n};
  s.delay = LoopDelay{DelayKernel{}, tau, 0.0};
  return s;
}

TEST(StabilityChart, StickChartAgreesWithTheArgumentPrincipleAndTheExactBoundary) {
  const auto p = makePlant(PlantKind::StickCart);
  const double m = 0.1, tau = 0.05;
  ChartSpec s = stickChart(*p, 25, tau);
  s.threads = 2;
  const ChartResult r = stabilityChart(s);
  EXPECT_EQ(r.removed_zero_roots, 2);  // the base drifts: x has no gain
  int stable = 0;
  for (const auto& c : r.cells) {
    ASSERT_TRUE(c.certified);
    Gains k;
    k.P[1] = c.x;
    k.D[1] = c.y;
    const ArgumentCount a = countRootsRightOf(closedLoop(r.reduced, k, s.delay));
    ASSERT_TRUE(a.valid);
    EXPECT_EQ(c.unstable, a.right) << "P " << c.x << " D " << c.y;
    if (c.unstable == 0) {
      ++stable;
      EXPECT_GT(c.x, m * g);  // eq. 3.2: P > m g is necessary
      EXPECT_LT(c.abscissa, 0.0);
    }
  }
  EXPECT_GT(stable, 50);
}

TEST(StabilityChart, ResultDoesNotDependOnTheThreadCount) {
  const auto p = makePlant(PlantKind::StickCart);
  ChartSpec s = stickChart(*p, 12, 0.07);
  s.threads = 1;
  const ChartResult a = stabilityChart(s);
  s.threads = 2;
  const ChartResult b = stabilityChart(s);
  ASSERT_EQ(a.cells.size(), b.cells.size());
  for (std::size_t i = 0; i < a.cells.size(); ++i) {
    EXPECT_EQ(a.cells[i].abscissa, b.cells[i].abscissa);  // bit for bit
    EXPECT_EQ(a.cells[i].unstable, b.cells[i].unstable);
  }
}

// Paper 003 Fig. 5 (digital, tau = T = 0.04 s, d_psi = 0.2): the experimental point is
// stable, and each cell is the single map's spectral radius.
TEST(StabilityChart, DigitalChartIsTheSampledMapsSpectralRadius) {
  const auto p = makePlant(PlantKind::ReactionWheel);
  ChartSpec s;
  s.plant = p.get();
  s.actuation = Actuation::Effort;
  s.ch = characteristic(*p, Actuation::Effort);
  s.fixed = makeGains(*p, Actuation::Effort, {{"dpsi", 0.2}});
  s.x = {gainAxis(*p, Actuation::Effort, "pphi"), 79.3 - 40, 79.3 + 40, 3};
  s.y = {gainAxis(*p, Actuation::Effort, "dphi"), 12.96 - 6, 12.96 + 6, 3};
  s.sampling = Sampling{0.04, 1};
  const ChartResult r = stabilityChart(s);
  EXPECT_TRUE(r.digital);
  EXPECT_EQ(r.removed_zero_roots, 1);  // the wheel's angle
  const ChartCell& mid = r.at(1, 1);
  EXPECT_DOUBLE_EQ(mid.x, 79.3);
  EXPECT_EQ(mid.unstable, 0);
  for (const auto& c : r.cells) {
    StateSpace ss = stateSpace(*p, Actuation::Effort);
    Eigen::RowVectorXd K = feedbackRow(
        ss, *p, makeGains(*p, Actuation::Effort, {{"pphi", c.x}, {"dphi", c.y}, {"dpsi", 0.2}}));
    dropUnobserved(ss, K);
    const Multipliers m = multipliers(sampledMap(ss, K, 0.04, 1).G);
    EXPECT_NEAR(c.radius, m.radius, 1e-14);
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
