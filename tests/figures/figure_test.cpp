// The figure library (figures/figure.h): layers land where their data says, measured from
// the pixels; texts stay inside the figure and apart at every size; files by extension.

#include "figures/figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "image/png_io.h"
#include "tests/temp_files.h"

namespace balance::figures {
namespace {
namespace BALANCE_UNITY_ID {

const Color kRed = Color::rgb8(200, 30, 30), kBlue = Color::rgb8(30, 60, 200),
            kGreen = Color::rgb8(40, 120, 60), kYellow = Color::rgb8(250, 220, 40);

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "figure_test_" + name;
}

// The pixel at data point (x, y), as 8-bit RGB.
Color at(const Rendered& r, double x, double y) {
  const auto* p = r.image.pixel(static_cast<int>(std::floor(r.layout.px(x))),
                                static_cast<int>(std::floor(r.layout.py(y))));
  return Color::rgb8(p[0], p[1], p[2]);
}

bool near(const Color& a, const Color& b, double tol = 1.5 / 255) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

Figure unitFigure(int w = 400, int h = 300) {
  Figure f(w, h);
  f.setTitle("a title");
  f.setX({"x [m]", 0.0, 1.0});
  f.setY({"y [s]", 0.0, 1.0});
  return f;
}

TEST(Figure, RegionCellsHaveTheirClassColourAtTheirCentres) {
  Figure f = unitFigure();
  RegionLayer r;
  r.grid = {2, 2, 0.0, 1.0, 0.0, 1.0};
  r.values = {0, 1, 2, 3};  // (0,0) (1,0) bottom row, then the top row
  r.color = [](int v) {
    const Color c[] = {kRed, kBlue, kGreen, kYellow};
    return c[v];
  };
  f.add(r);
  const Rendered img = f.render();
  EXPECT_TRUE(near(at(img, 0.25, 0.25), kRed));
  EXPECT_TRUE(near(at(img, 0.75, 0.25), kBlue));
  EXPECT_TRUE(near(at(img, 0.25, 0.75), kGreen));
  EXPECT_TRUE(near(at(img, 0.75, 0.75), kYellow));
  // The image is opaque everywhere.
  for (std::size_t i = 3; i < img.image.rgba.size(); i += 4) ASSERT_EQ(img.image.rgba[i], 255);
}

TEST(Figure, RegionLabelsPrintTheClassInsideTheAxes) {
  Figure f = unitFigure();
  RegionLayer r;
  r.grid = {10, 10, 0.0, 1.0, 0.0, 1.0};
  for (int j = 0; j < 10; ++j) {
    for (int i = 0; i < 10; ++i) r.values.push_back(i < 5 ? 0 : 7);
  }
  r.color = [](int v) { return v == 0 ? kGreen : kBlue; };
  r.label = [](int v) { return std::to_string(v); };
  f.add(r);
  const Rendered img = f.render();
  int labels = 0;
  for (const auto& t : img.layout.texts) {
    if (t.role != TextBox::Role::RegionLabel) continue;
    ++labels;
    const double cx = 0.5 * (t.x0 + t.x1);
    EXPECT_EQ(t.text, cx < img.layout.px(0.5) ? "0" : "7");
    EXPECT_GE(t.x0, img.layout.left);
    EXPECT_LE(t.x1, img.layout.right);
  }
  EXPECT_EQ(labels, 2);
}

TEST(Figure, HeatMapCellsTakeTheEndsOfTheScale) {
  Figure f = unitFigure();
  HeatMapLayer h;
  h.grid = {2, 1, 0.0, 1.0, 0.0, 1.0};
  h.values = {0.0, 10.0};
  h.lo = 0.0;
  h.hi = 10.0;
  h.scale = ColorScale({kRed, kBlue});
  h.legend = "value";
  f.add(h);
  const Rendered img = f.render();
  EXPECT_TRUE(near(at(img, 0.25, 0.5), kRed));
  EXPECT_TRUE(near(at(img, 0.75, 0.5), kBlue));
  EXPECT_TRUE(
      near(ColorScale({kRed, kBlue}).at(0.5),
           Color{0.5 * (kRed.r + kBlue.r), 0.5 * (kRed.g + kBlue.g), 0.5 * (kRed.b + kBlue.b), 1.0},
           1e-12));
  bool legend = false;
  for (const auto& t : img.layout.texts) legend |= t.text == "value 0 to 10";
  EXPECT_TRUE(legend);
}

TEST(Figure, LinesAndMarkersAreWhereTheirDataIsAndClippedToTheAxes) {
  Figure f = unitFigure();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // A horizontal line at y = 0.25 reaching far outside the axes, a break, a piece at 0.75.
  f.add(LineLayer{{{-5.0, 0.25}, {5.0, 0.25}, {nan, nan}, {0.2, 0.75}, {0.4, 0.75}},
                  kBlue,
                  3.0,
                  false,
                  "line"});
  f.add(ScatterLayer{{{0.8, 0.5}}, kRed, 5.0, "points"});
  const Rendered img = f.render();
  EXPECT_TRUE(near(at(img, 0.5, 0.25), kBlue));
  EXPECT_TRUE(near(at(img, 0.3, 0.75), kBlue));
  EXPECT_TRUE(near(at(img, 0.6, 0.75), kWhite));  // after the break
  EXPECT_TRUE(near(at(img, 0.5, 0.5), kWhite));
  EXPECT_TRUE(near(at(img, 0.8, 0.5), kRed));
  EXPECT_TRUE(near(at(img, 0.9, 0.5), kWhite));
  // Outside the axes, the line is clipped: the pixel left of the frame on its row is white.
  const auto* p = img.image.pixel(static_cast<int>(img.layout.left) - 20,
                                  static_cast<int>(img.layout.py(0.25)));
  EXPECT_TRUE(near(Color::rgb8(p[0], p[1], p[2]), kWhite));
  int legend = 0;
  for (const auto& t : img.layout.texts) legend += t.role == TextBox::Role::Legend;
  EXPECT_EQ(legend, 2);
}

bool overlap(const TextBox& a, const TextBox& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

// Issue 20: no text cut by the figure's edge, none over another, at large and small sizes.
TEST(Figure, TextsStayInsideTheFigureAndApart) {
  const std::pair<int, int> sizes[] = {{900, 700}, {400, 300}, {300, 240}};
  for (const auto& [w, h] : sizes) {
    Figure f(w, h);
    f.setTitle("reaction-wheel pendulum, T = 0.04 s, Q_qs = 0.000537, Q_max = 0.0537, 90 s");
    f.setX({"pphi [1/s^2]", -0.377, 150.377});
    f.setY({"dphi [1/s]", -0.0628, 25.0628});
    f.setNote("numbers: roots in the right half-plane in each region");
    f.add(LineLayer{{{0, 0}, {150, 25}}, kBlue, 2.0, false, "D-curves, \u03c9 > 0"});
    f.addLegend({LegendEntry::Mark::Swatch, kGreen, "decays to rest", std::nullopt});
    f.addLegend({LegendEntry::Mark::Swatch, kWhite, "falls", std::nullopt});
    const Rendered img = f.render();
    const auto& texts = img.layout.texts;
    ASSERT_GE(texts.size(), 10u) << w << "x" << h;
    for (std::size_t a = 0; a < texts.size(); ++a) {
      const TextBox& t = texts[a];
      EXPECT_GE(t.x0, 0.0) << t.text << " at " << w << "x" << h;
      EXPECT_GE(t.y0, 0.0) << t.text << " at " << w << "x" << h;
      EXPECT_LE(t.x1, w) << t.text << " at " << w << "x" << h;
      EXPECT_LE(t.y1, h) << t.text << " at " << w << "x" << h;
      for (std::size_t b = a + 1; b < texts.size(); ++b) {
        EXPECT_FALSE(overlap(t, texts[b]))
            << "'" << t.text << "' over '" << texts[b].text << "' at " << w << "x" << h;
      }
    }
  }
}

TEST(Figure, FilesAreWrittenByTheirExtension) {
  const Figure f = unitFigure();
  const std::string png = temp("f.png"), upper = temp("f.PNG"), svg = temp("f.svg"),
                    pdf = temp("f.pdf");
  f.save(png);
  f.save(upper);
  f.save(svg);
  f.save(pdf);
  EXPECT_TRUE(image::readPng(png).rgba == f.render().image.rgba);
  EXPECT_EQ(testing::readFile(upper), testing::readFile(png));
  EXPECT_NE(testing::readFile(svg).find("<svg"), std::string::npos);
  EXPECT_EQ(testing::readFile(pdf).substr(0, 5), "%PDF-");
  for (const auto& p : {png, upper, svg, pdf}) std::remove(p.c_str());
  EXPECT_EQ(formatOf("a.Svg"), FigureFormat::Svg);
  EXPECT_THROW(formatOf("a.jpg"), std::invalid_argument);
  EXPECT_THROW(formatOf("png"), std::invalid_argument);
  EXPECT_THROW(f.save(temp("f.jpg")), std::invalid_argument);
}

TEST(Figure, AnUnwritableFileFailsNamingIt) {
  const Figure f = unitFigure();
  for (const std::string p :
       {"/nonexistent-dir/f.png", "/nonexistent-dir/f.svg", "/nonexistent-dir/f.pdf"}) {
    try {
      f.save(p);
      ADD_FAILURE() << "no error for " << p;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
  }
}

TEST(Figure, BadAxesAndGridsAreRefused) {
  Figure f(300, 200);
  EXPECT_THROW(f.setX({"x", 1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(f.setY({"y", 0.0, std::numeric_limits<double>::infinity()}), std::invalid_argument);
  RegionLayer r;
  r.grid = {2, 2, 0.0, 1.0, 0.0, 1.0};
  r.values = {0, 1, 2};
  r.color = [](int) { return kRed; };
  EXPECT_THROW(f.add(r), std::invalid_argument);
  EXPECT_THROW(Figure(4, 4), std::invalid_argument);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::figures
