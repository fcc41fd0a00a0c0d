// figures/psychometric_figure.h: Wilson's score interval against its closed forms at 0 and n
// successes and against the textbook value at 5 of 10, and the picture drawn with its curve
// (blue) and threshold (red) where the fit puts them.

#include "figures/psychometric_figure.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace balance::figures {
namespace {
namespace BALANCE_UNITY_ID {

constexpr double kZ = 1.959963984540054;

TEST(PsychometricFigure, WilsonIntervalsMatchTheirClosedForms) {
  // k = 0: [0, z^2 / (n + z^2)]; k = n: its mirror.
  const auto zero = wilsonInterval(0, 10);
  EXPECT_NEAR(zero.lo, 0.0, 1e-15);
  EXPECT_NEAR(zero.hi, kZ * kZ / (10 + kZ * kZ), 1e-12);  // 0.2775
  const auto all = wilsonInterval(10, 10);
  EXPECT_NEAR(all.lo, 10 / (10 + kZ * kZ), 1e-12);
  EXPECT_NEAR(all.hi, 1.0, 1e-15);
  // 5 of 10: centred on 0.5, half-width z sqrt(n/4 + z^2/4) / (n + z^2) = 0.2634 (0.2366-0.7634).
  const auto half = wilsonInterval(5, 10);
  EXPECT_NEAR(half.lo, 0.5 - kZ * std::sqrt(2.5 + kZ * kZ / 4) / (10 + kZ * kZ), 1e-12);
  EXPECT_NEAR(half.lo, 0.2366, 1e-4);
  EXPECT_NEAR(half.hi, 0.7634, 1e-4);
  EXPECT_TRUE(std::isnan(wilsonInterval(0, 0).lo));
}

TEST(PsychometricFigure, DrawsTheCurveAndTheThresholdWhereTheFitPutsThem) {
  PsychometricPicture p;
  p.title = "test";
  p.x_label = "visual_delay [s]";
  p.levels = {{0.0, 10, 10}, {0.05, 10, 6}, {0.1, 10, 1}};
  p.fit.shape = {sim::PsychometricModel::Logistic, true, 0.06, 0.01};
  p.fit.threshold50 = 0.06;
  p.threshold50 = {0.05, 0.07};
  const Rendered r = psychometricFigure(p).render();
  const Layout& l = r.layout;
  // The red threshold line crosses the axes at x = 0.06; the blue curve passes 0.5 there.
  const auto pixel = [&](double x, double y) {
    const int px = static_cast<int>(std::lround(l.px(x))),
              py = static_cast<int>(std::lround(l.py(y)));
    const std::size_t i = 4 * (static_cast<std::size_t>(py) * r.image.width + px);
    return std::array<int, 3>{r.image.rgba[i], r.image.rgba[i + 1], r.image.rgba[i + 2]};
  };
  const auto red = pixel(0.06, 0.9);
  EXPECT_GT(red[0], 150);
  EXPECT_LT(red[1], 100);
  const auto blue = pixel(0.03, sim::successProbability(p.fit.shape, 0, 0, 0.03));
  EXPECT_GT(blue[2], 150);
  EXPECT_LT(blue[0], 100);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::figures
