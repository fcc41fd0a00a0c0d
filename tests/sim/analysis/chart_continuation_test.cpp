// sim/analysis/continued_spectrum + line_count: the continuation path of stabilityChart gives,
// on the existing charts' grids (docs/analysis.md: the stick, model 1.4.2, the reaction
// wheel), every verdict of the from-scratch path (unstable-root count, stable, certified,
// on-axis, type), the same spectral abscissa and rightmost root to Newton's accuracy, and the
// line counter gives argument_count.h's counts.

#include <gtest/gtest.h>

#include <cmath>

#include "sim/analysis/argument_count.h"
#include "sim/analysis/line_count.h"
#include "sim/analysis/stability_chart.h"
#include "sim/plant_registry.h"

namespace balance::sim {
namespace {
namespace BALANCE_UNITY_ID {

ChartSpec namedChart(const Plant& p, int which, int n) {
  ChartSpec s;
  s.plant = &p;
  s.actuation = Actuation::Effort;
  s.ch = characteristic(p, Actuation::Effort);
  if (which == 0) {  // the stick, paper 001 Fig. 3's window
    s.x = {gainAxis(p, Actuation::Effort, "P"), 0.75, 1.75, n};
    s.y = {gainAxis(p, Actuation::Effort, "D"), 0.0, 0.2, n};
    s.delay = LoopDelay{DelayKernel{}, 0.05, 0.0};
  } else if (which == 1) {  // model 1.4.2 at 0.08 s, the quintuple-root design's Ppsi, Dpsi
    s.fixed = makeGains(p, Actuation::Effort, {{"Ppsi", 16.306}, {"Dpsi", 4.420}});
    s.x = {gainAxis(p, Actuation::Effort, "Px"), -30.0, 0.0, n};
    s.y = {gainAxis(p, Actuation::Effort, "Dx"), -10.0, 0.0, n};
    s.delay = LoopDelay{DelayKernel{}, 0.08, 0.0};
  } else {  // the reaction wheel, analogue, paper 003's tau = 0.04 s and dpsi = 0.2
    s.fixed = makeGains(p, Actuation::Effort, {{"dpsi", 0.2}});
    s.x = {gainAxis(p, Actuation::Effort, "pphi"), 0.0, 150.0, n};
    s.y = {gainAxis(p, Actuation::Effort, "dphi"), 0.0, 25.0, n};
    s.delay = LoopDelay{DelayKernel{}, 0.04, 0.0};
  }
  s.threads = 2;
  return s;
}

void expectSameVerdicts(const ChartSpec& spec, int min_continued, int min_each = 50) {
  ChartSpec s = spec;
  s.method = ChartMethod::Scratch;
  const ChartResult ref = stabilityChart(s);
  s.method = ChartMethod::Continuation;
  const ChartResult fast = stabilityChart(s);
  EXPECT_EQ(ref.continued, 0);
  EXPECT_GE(fast.continued, min_continued);
  ASSERT_EQ(ref.cells.size(), fast.cells.size());
  int stable = 0, unstable = 0;
  for (std::size_t k = 0; k < ref.cells.size(); ++k) {
    const ChartCell &a = ref.cells[k], &b = fast.cells[k];
    const std::string where = "P " + std::to_string(a.x) + " D " + std::to_string(a.y);
    ASSERT_TRUE(a.certified) << where;  // the reference is certified everywhere on these grids
    EXPECT_EQ(a.unstable, b.unstable) << where;
    EXPECT_EQ(a.certified, b.certified) << where;
    EXPECT_EQ(a.on_boundary, b.on_boundary) << where;
    EXPECT_EQ(a.type, b.type) << where;
    // Both are Newton-refined roots of the same function (residual <= 1e-9 of its terms).
    EXPECT_NEAR(a.abscissa, b.abscissa, 1e-8 * (1.0 + std::abs(a.rightmost))) << where;
    EXPECT_NEAR(std::abs(a.rightmost - b.rightmost), 0.0, 1e-8 * (1.0 + std::abs(a.rightmost)))
        << where;
    (a.unstable == 0 && !a.on_boundary ? stable : unstable) += 1;
  }
  // The grids cross the boundary: both verdicts occur many times.
  EXPECT_GE(stable, min_each);
  EXPECT_GE(unstable, min_each);
}

TEST(ChartContinuation, StickVerdictsEqualTheFromScratchPath) {
  const auto p = makePlant(PlantKind::StickCart);
  expectSameVerdicts(namedChart(*p, 0, 50), 2000);
}

TEST(ChartContinuation, Model142VerdictsEqualTheFromScratchPath) {
  const auto p = makePlant(PlantKind::BallBeam);
  expectSameVerdicts(namedChart(*p, 1, 30), 700);
}

TEST(ChartContinuation, ReactionWheelVerdictsEqualTheFromScratchPath) {
  const auto p = makePlant(PlantKind::ReactionWheel);
  expectSameVerdicts(namedChart(*p, 2, 40), 1400);
}

// A gamma kernel with a dead time (Q = P0 L) and a stick at a longer delay: other Q, h.
TEST(ChartContinuation, GammaKernelAndLongerDelayVerdictsEqualTheFromScratchPath) {
  const auto p = makePlant(PlantKind::StickCart);
  ChartSpec s = namedChart(*p, 0, 25);
  s.delay = LoopDelay{DelayKernel{DelayKernel::Kind::Gamma, 2}, 0.03, 0.01};
  expectSameVerdicts(s, 400, 10);
  s = namedChart(*p, 0, 25);
  s.delay = LoopDelay{DelayKernel{}, 0.07, 0.0};
  expectSameVerdicts(s, 400, 10);
}

// A chart from P = D = 0 (a corner without delayed terms: analysed from scratch) continues
// the other points.
TEST(ChartContinuation, ChartFromZeroGainsVerdictsEqualTheFromScratchPath) {
  const auto p = makePlant(PlantKind::StickCart);
  ChartSpec s = namedChart(*p, 0, 20);
  s.x.lo = 0.0;
  expectSameVerdicts(s, 300, 10);
}

// Shards compute their rows exactly as one process does (a row depends only on itself).
TEST(ChartContinuation, ShardsGiveTheSingleProcessRowsBitForBit) {
  const auto p = makePlant(PlantKind::StickCart);
  ChartSpec s = namedChart(*p, 0, 20);
  const ChartResult whole = stabilityChart(s);
  s.shards = 3;
  for (s.shard = 0; s.shard < 3; ++s.shard) {
    s.threads = 1 + s.shard % 2;
    const ChartResult part = stabilityChart(s);
    for (int j = s.shard; j < s.y.n; j += 3) {
      for (int i = 0; i < s.x.n; ++i) {
        EXPECT_EQ(part.at(i, j).abscissa, whole.at(i, j).abscissa);
        EXPECT_EQ(part.at(i, j).unstable, whole.at(i, j).unstable);
        EXPECT_EQ(part.at(i, j).rightmost, whole.at(i, j).rightmost);
      }
    }
  }
}

// The line counter is argument_count.h's count, on lines left and right of the roots.
TEST(LineCount, AgreesWithTheArgumentPrinciple) {
  const auto p = makePlant(PlantKind::StickCart);
  const ChartSpec s = namedChart(*p, 0, 2);
  const Characteristic ch = s.ch.reduced({"P", "D"});
  const auto at = [&](double P, double D) {
    Gains g;
    gainRef(g, s.x.gain) = s.x.gain.scale * P;
    gainRef(g, s.y.gain) = s.y.gain.scale * D;
    return closedLoop(ch, g, s.delay);
  };
  const std::vector<QuasiPolynomial> corners{at(0.75, 0.0), at(1.75, 0.0), at(0.75, 0.2),
                                             at(1.75, 0.2)};
  Gains unit;
  gainRef(unit, s.x.gain) = s.x.gain.scale;
  const Polynomial dR = closedLoop(ch, unit, s.delay).R;
  int compared = 0;
  for (double sigma : {-0.2, -1.0, -4.0, -10.0, -20.0}) {
    const LineCounter counter(corners, sigma, dR);
    for (double P = 0.75; P <= 1.75; P += 0.1) {
      for (double D = 0.0; D <= 0.2; D += 0.025) {
        const QuasiPolynomial f = at(P, D);
        const ArgumentCount a = countRootsRightOf(f, sigma);
        const std::optional<LineCount> c = counter.count(f);
        if (!a.valid || a.on_line || !c) continue;
        EXPECT_EQ(c->right, a.right) << "sigma " << sigma << " P " << P << " D " << D;
        EXPECT_GT(c->reach, 0.0);
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 400);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::sim
