// Stability-chart and sweep figures (figures/stability_figures.h): each grid point's cell
// has its count's (class's) colour, region counts are printed in their regions, the legend
// names what is drawn, and the sweep's linear boundary lies on the cell edge where the
// spectral radius crosses 1.

#include "figures/stability_figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace balance::figures {
namespace {
namespace BALANCE_UNITY_ID {

Color pixel(const Rendered& r, double x, double y) {
  const auto* p = r.image.pixel(static_cast<int>(std::floor(r.layout.px(x))),
                                static_cast<int>(std::floor(r.layout.py(y))));
  return Color::rgb8(p[0], p[1], p[2]);
}

bool hasText(const Rendered& r, TextBox::Role role, const std::string& text) {
  for (const auto& t : r.layout.texts) {
    if (t.role == role && t.text == text) return true;
  }
  return false;
}

// A result of nx x ny cells, row-major (y outer, as the analysis fills them): cell(i, j) is
// the cell of column i, row j.
template <typename Result, typename MakeCell>
Result grid(int nx, int ny, const MakeCell& cell) {
  Result r;
  r.x_n = nx;
  r.y_n = ny;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) r.cells.push_back(cell(i, j));
  }
  return r;
}

// 20 x 10 points on P in [1, 2], D in [0, 1]: 0 unstable roots for P > 1.5, 1 below, and
// one uncertified column at the far right.
sim::ChartResult chart() {
  return grid<sim::ChartResult>(20, 10, [](int i, int j) {
    sim::ChartCell c;
    c.x = 1.0 + i / 19.0;
    c.y = j / 9.0;
    c.unstable = c.x > 1.5 ? 0 : 1;
    c.certified = i != 19;
    return c;
  });
}

TEST(StabilityFigures, ChartCellsRegionsAndLegend) {
  sim::DCurve curve;
  curve.points = {{0.0, 1.5, -1.0}, {0.0, 1.5, 2.0}};  // beyond the axes on both ends: clipped
  curve.zero_frequency = true;
  const Rendered r =
      stabilityChartFigure(chart(), {curve}, {"t", "P [N/rad]", "D [N s/rad]"}).render();
  // The axes span the cells: half a step beyond the first and last points.
  EXPECT_NEAR(r.layout.x.lo, 1.0 - 0.5 / 19.0, 1e-12);
  EXPECT_NEAR(r.layout.y.hi, 1.0 + 0.5 / 9.0, 1e-12);
  EXPECT_EQ(pixel(r, 1.2, 0.5), Color::rgb8(215, 228, 240));  // 1 unstable root
  EXPECT_EQ(pixel(r, 1.8, 0.5), Color::rgb8(70, 130, 70));    // stable
  EXPECT_EQ(pixel(r, 2.0, 0.5), Color::rgb8(230, 120, 120));  // not certified
  EXPECT_EQ(pixel(r, 1.5, 0.3), Color::rgb8(200, 30, 30));    // the omega = 0 line
  EXPECT_TRUE(hasText(r, TextBox::Role::RegionLabel, "0"));
  EXPECT_TRUE(hasText(r, TextBox::Role::RegionLabel, "1"));
  EXPECT_TRUE(hasText(r, TextBox::Role::Legend, "stable (0 unstable roots)"));
  EXPECT_TRUE(hasText(r, TextBox::Role::Legend, "1 unstable root"));
  EXPECT_TRUE(hasText(r, TextBox::Role::Legend, "not certified"));
  EXPECT_TRUE(hasText(r, TextBox::Role::Legend, "D-curve, \u03c9 = 0"));
  EXPECT_TRUE(hasText(r, TextBox::Role::XLabel, "P [N/rad]"));
  EXPECT_TRUE(hasText(r, TextBox::Role::YLabel, "D [N s/rad]"));
  EXPECT_TRUE(hasText(r, TextBox::Role::Title, "t"));
}

TEST(StabilityFigures, SweepClassesAndTheLinearBoundary) {
  const auto s = grid<sim::SweepResult>(10, 10, [](int i, int j) {
    sim::SweepCell c;
    c.x = i;
    c.y = j;
    c.radius = i < 5 ? 1.2 : 0.8;  // the boundary: the edge x = 4.5
    c.cls =
        i < 5 ? sim::SweepClass::Falls : (j < 5 ? sim::SweepClass::Rest : sim::SweepClass::Bounded);
    return c;
  });
  const Rendered r = sweepFigure(s, {"sweep", "pphi [1/s^2]", "dphi [1/s]"}).render();
  EXPECT_EQ(pixel(r, 2.0, 2.0), Color::rgb8(255, 255, 255));  // falls
  EXPECT_EQ(pixel(r, 7.0, 2.0), Color::rgb8(40, 120, 60));    // rest
  EXPECT_EQ(pixel(r, 7.0, 7.0), Color::rgb8(150, 215, 150));  // bounded
  EXPECT_EQ(pixel(r, 4.5, 5.2), Color::rgb8(0, 140, 0));      // the boundary line
  EXPECT_TRUE(hasText(r, TextBox::Role::Legend, "linear stability boundary (spectral radius 1)"));
  EXPECT_TRUE(hasText(r, TextBox::Role::Legend, "transient stabilization"));
}

// A delay volume's map: each cell in the scale's colour of its critical delay on the delays'
// range, cells stable at no delay empty (white), the legend naming the scale.
TEST(StabilityFigures, CriticalDelayMapColoursEachCellByItsDelay) {
  auto v = grid<sim::VolumeResult>(10, 10, [](int i, int j) {
    sim::VolumeCell c;
    c.x = i;
    c.y = j;
    c.critical = i < 3 ? std::nan("") : (i < 6 ? 0.02 : 0.1);
    c.beyond = false;
    return c;
  });
  v.delays = {0.02, 0.06, 0.1};
  const Rendered r = criticalDelayFigure(v, {"volume", "P [N/rad]", "D [N s/rad]"}).render();
  const ColorScale scale = ColorScale::viridis();
  EXPECT_EQ(pixel(r, 1.0, 5.0), kWhite);         // stable at no delay
  EXPECT_EQ(pixel(r, 4.0, 5.0), scale.at(0.0));  // critical delay 0.02 s: the low end
  EXPECT_EQ(pixel(r, 8.0, 5.0), scale.at(1.0));  // 0.1 s: the high end
  EXPECT_TRUE(hasText(r, TextBox::Role::Title, "volume"));
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::figures
