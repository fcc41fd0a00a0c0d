// The identification picture (figures/identify_figure.h): the 95 % ellipse of a cloud against
// its closed form, and the two panels stacked at their sizes.

#include "figures/identify_figure.h"

#include <gtest/gtest.h>

#include <cmath>

namespace balance::figures {
namespace {
namespace BALANCE_UNITY_ID {

// Four points (+-1, 0), (0, +-2): mean 0, covariance diag(2/3, 8/3) (n - 1 = 3), so the
// chi-square(2) 95 % ellipse has semi-axes sqrt(5.991 x 2/3) along x and sqrt(5.991 x 8/3)
// along y: every point of the polyline satisfies x^2 / (2/3) + y^2 / (8/3) = 5.991.
TEST(IdentifyFigure, TheEllipseIsTheCovariancesChiSquareContour) {
  const std::vector<Point> cloud = {{1, 0}, {-1, 0}, {0, 2}, {0, -2}};
  const std::vector<Point> e = covarianceEllipse(cloud);
  ASSERT_GT(e.size(), 10u);
  double xmax = 0, ymax = 0;
  for (const Point& p : e) {
    EXPECT_NEAR(p.x * p.x / (2.0 / 3) + p.y * p.y / (8.0 / 3), 5.991, 1e-9);
    xmax = std::max(xmax, std::abs(p.x));
    ymax = std::max(ymax, std::abs(p.y));
  }
  EXPECT_NEAR(ymax, std::sqrt(5.991 * 8.0 / 3), 1e-9);
  EXPECT_NEAR(xmax, std::sqrt(5.991 * 2.0 / 3), 1e-2);               // sampled at 96 angles
  EXPECT_TRUE(covarianceEllipse({{0, 0}, {1, 1}}).empty());          // too few points
  EXPECT_TRUE(covarianceEllipse({{0, 0}, {1, 1}, {2, 2}}).empty());  // on a line
}

TEST(IdentifyFigure, TwoPanelsOneAboveTheOther) {
  IdentifyPicture p;
  p.title = "trial 1";
  for (int k = 0; k < 100; ++k) {
    p.t.push_back(0.01 * k);
    p.logged.push_back(std::sin(0.1 * k));
    p.predicted.push_back(k < 10 ? std::nan("") : std::sin(0.1 * k));
  }
  p.mv_label = "mv_cmd [N]";
  p.chart.x_n = p.chart.y_n = 2;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      sim::ChartCell c;
      c.x = i;
      c.y = j;
      c.unstable = i + j;
      p.chart.cells.push_back(c);
    }
  }
  p.chart_labels = {"chart", "P [N/rad]", "D [N s/rad]"};
  p.fit = {0.5, 0.5};
  p.replicates = {{0.4, 0.5}, {0.6, 0.4}, {0.5, 0.6}};
  const image::Image img = identifyImage(p, 600, 400);
  EXPECT_EQ(img.width, 600);
  EXPECT_EQ(img.height, 800);
  EXPECT_EQ(img.rgba.size(), 600u * 800u * 4u);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::figures
