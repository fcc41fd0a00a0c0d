// Issue 20: chart tick labels printed wrong ("2E" for 20, "23" for 25: the last glyph cut).
// Charts with known axis ranges (those of the pictures in docs/) are rendered, and:
// - at the size the commands draw (900 x 700), every tick label's pixels are read back with
//   OCR (Debian's tesseract-ocr) and must be the text the chart meant to print;
// - at that size and at smaller ones, every label's pixels equal the same text drawn alone at
//   the same place (nothing cuts or covers a glyph; tesseract drops decimal points of text
//   this small, so below the commands' size the comparison stands alone);
// - the text of each label is the value at its tick, to a pixel.
// A control shows the OCR does catch a label with its last glyph cut.

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include <unistd.h>
#include <vector>

#include "figures/figure.h"
#include "figures/stability_figures.h"
#include "figures/text.h"
#include "image/png_io.h"

namespace balance::figures {
namespace {
namespace BALANCE_UNITY_ID {

// Crop margin around a label's ink (px): less than the 4 px between a label and its tick.
constexpr int kMargin = 3;
// Labels are upscaled before OCR: tesseract reads glyphs 20-40 px tall best.
constexpr int kScale = 3;

struct Crop {
  int x0, y0, x1, y1;
};

Crop cropOf(const TextBox& t, const image::Image& img) {
  return {std::max(0, static_cast<int>(std::floor(t.x0)) - kMargin),
          std::max(0, static_cast<int>(std::floor(t.y0)) - kMargin),
          std::min(img.width, static_cast<int>(std::ceil(t.x1)) + kMargin),
          std::min(img.height, static_cast<int>(std::ceil(t.y1)) + kMargin)};
}

// The crops, grey, scaled up bilinearly, one under the other on a white page with wide
// gaps: one tesseract run reads a whole axis, a line per label.
image::Image page(const image::Image& img, const std::vector<Crop>& crops) {
  constexpr int kBorder = 24;
  int w = 0, h = kBorder;
  for (const Crop& c : crops) {
    w = std::max(w, (c.x1 - c.x0) * kScale);
    h += (c.y1 - c.y0) * kScale + kBorder;
  }
  w += 2 * kBorder;
  image::Image out{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4, 255)};
  int top = kBorder;
  for (const Crop& c : crops) {
    auto grey = [&](int x, int y) {
      x = std::clamp(x, c.x0, c.x1 - 1);
      y = std::clamp(y, c.y0, c.y1 - 1);
      const auto* p = img.pixel(x, y);
      return p[0] * 0.299 + p[1] * 0.587 + p[2] * 0.114;
    };
    const int cw = (c.x1 - c.x0) * kScale, ch = (c.y1 - c.y0) * kScale;
    for (int y = 0; y < ch; ++y) {
      for (int x = 0; x < cw; ++x) {
        const double sx = c.x0 + (x + 0.5) / kScale - 0.5, sy = c.y0 + (y + 0.5) / kScale - 0.5;
        const int ix = static_cast<int>(std::floor(sx)), iy = static_cast<int>(std::floor(sy));
        const double fx = sx - ix, fy = sy - iy;
        const double v = (1 - fy) * ((1 - fx) * grey(ix, iy) + fx * grey(ix + 1, iy)) +
                         fy * ((1 - fx) * grey(ix, iy + 1) + fx * grey(ix + 1, iy + 1));
        auto* q = out.pixel(x + kBorder, y + top);
        q[0] = q[1] = q[2] = static_cast<std::uint8_t>(std::lround(v));
      }
    }
    top += ch + kBorder;
  }
  return out;
}

// What tesseract reads, a line per label: digits, minus and decimal point only. One thread
// (OMP_THREAD_LIMIT): the test runs beside others on two cores.
std::vector<std::string> ocr(const image::Image& lines) {
  // One file per process: ctest -j runs these cases side by side in the same TempDir.
  const std::string path =
      ::testing::TempDir() + "ocr_labels_" + std::to_string(::getpid()) + ".png";
  image::writePng(path, lines);
  const std::string cmd = std::string("OMP_THREAD_LIMIT=1 '") + BALANCE_TESSERACT + "' '" + path +
                          "' stdout --psm 6 -c tessedit_char_whitelist=0123456789.- 2>/dev/null";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return {"<tesseract did not start>"};
  std::vector<std::string> out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p) != nullptr) {
    std::string line = buf;
    line.erase(std::remove_if(line.begin(), line.end(), [](char ch) { return std::isspace(ch); }),
               line.end());
    if (!line.empty()) out.push_back(line);
  }
  pclose(p);
  std::remove(path.c_str());
  return out;
}

bool haveTesseract() {
  if (std::string(BALANCE_TESSERACT).empty()) {
    ADD_FAILURE() << "tesseract not found at configure time: install tesseract-ocr "
                     "(scripts/deps.sh) and re-run cmake";
    return false;
  }
  return true;
}

// The text of each tick label is the value at its tick: the label's centre (x labels are
// centred on their tick, y labels middled on it) maps to the printed value within a pixel.
void expectLabelsAtTheirValues(const Layout& l, const std::string& what) {
  int n[2] = {0, 0};
  for (const TextBox& t : l.texts) {
    const bool is_x = t.role == TextBox::Role::XTick;
    if (!is_x && t.role != TextBox::Role::YTick) continue;
    ++n[is_x];
    const double c = is_x ? 0.5 * (t.x0 + t.x1) : 0.5 * (t.y0 + t.y1);
    const Axis& a = is_x ? l.x : l.y;
    const double per_px = (a.hi - a.lo) / (is_x ? (l.right - l.left) : (l.bottom - l.top));
    const double v = is_x ? a.lo + (c - l.left) * per_px : a.lo + (l.bottom - c) * per_px;
    EXPECT_NEAR(std::stod(t.text), v, per_px) << what << ": label '" << t.text << "'";
  }
  EXPECT_GE(n[0], 2) << what << ": y ticks";
  EXPECT_GE(n[1], 2) << what << ": x ticks";
}

// OCR of every tick label, an axis at a time.
void expectTickLabelsReadBack(const Rendered& r, const std::string& what) {
  for (const TextBox::Role role : {TextBox::Role::XTick, TextBox::Role::YTick}) {
    std::vector<Crop> crops;
    std::vector<std::string> meant;
    for (const TextBox& t : r.layout.texts) {
      if (t.role != role) continue;
      crops.push_back(cropOf(t, r.image));
      meant.push_back(t.text);
    }
    EXPECT_EQ(ocr(page(r.image, crops)), meant)
        << what << (role == TextBox::Role::XTick ? ": the x tick labels" : ": the y tick labels");
  }
}

// Each tick label's pixels (its ink and kMargin around) against the same text drawn alone,
// with the figure's tick style, at the same place on white.
void expectLabelsDrawnWhole(const Rendered& r, const FigureStyle& style, const std::string& what) {
  const int w = r.image.width, h = r.image.height;
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(s);
  const TextStyle tick{style.font, style.tick_px, kBlack};
  for (const TextBox& t : r.layout.texts) {
    if (t.role != TextBox::Role::XTick && t.role != TextBox::Role::YTick) continue;
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    const TextBox alone = drawText(cr, tick, t.text, t.x0, t.y0, 0.0, 0.0, t.role);
    cairo_surface_flush(s);
    EXPECT_NEAR(alone.x1, t.x1, 1e-9);
    const Crop c = cropOf(t, r.image);
    const unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    int worst = 0;
    for (int y = c.y0; y < c.y1; ++y) {
      for (int x = c.x0; x < c.x1; ++x) {
        std::uint32_t px;
        std::memcpy(&px, data + y * stride + 4 * x, 4);
        const int want[3] = {int(px >> 16) & 0xFF, int(px >> 8) & 0xFF, int(px) & 0xFF};
        const std::uint8_t* got = r.image.pixel(x, y);
        for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(want[k] - got[k]));
      }
    }
    EXPECT_LE(worst, 1) << what << ": label '" << t.text << "' differs from the text alone";
  }
  cairo_destroy(cr);
  cairo_surface_destroy(s);
}

// All three checks; OCR at the commands' size only.
void expectTickLabels(const Figure& f, const std::string& what) {
  const Rendered r = f.render();
  expectLabelsAtTheirValues(r.layout, what);
  expectLabelsDrawnWhole(r, FigureStyle::forSize(f.width(), f.height()), what);
  if (f.width() == kChartWidth && f.height() == kChartHeight) expectTickLabelsReadBack(r, what);
}

// An nx by ny grid of cells over [x0, x1] x [y0, y1], row-major (y outer, x inner);
// mark(cell, i, j) gives each cell its result.
template <class Result, class Mark>
Result gridOf(double x0, double x1, int nx, double y0, double y1, int ny, Mark mark) {
  Result r;
  r.x_n = nx;
  r.y_n = ny;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      typename decltype(r.cells)::value_type c;
      c.x = x0 + (x1 - x0) * i / (nx - 1);
      c.y = y0 + (y1 - y0) * j / (ny - 1);
      mark(c, i, j);
      r.cells.push_back(c);
    }
  }
  return r;
}

sim::ChartResult chart(double x0, double x1, int nx, double y0, double y1, int ny) {
  return gridOf<sim::ChartResult>(x0, x1, nx, y0, y1, ny, [&](sim::ChartCell& c, int i, int j) {
    c.unstable = i < nx / 3 ? 1 : (j < ny / 2 ? 0 : 2);
    c.certified = true;
  });
}

sim::SweepResult sweepOf(double x0, double x1, int nx, double y0, double y1, int ny) {
  return gridOf<sim::SweepResult>(x0, x1, nx, y0, y1, ny, [&](sim::SweepCell& c, int i, int j) {
    c.radius = i + j > nx / 2 ? 0.9 : 1.1;
    c.cls = c.radius < 1.0 ? sim::SweepClass::Rest : sim::SweepClass::Falls;
  });
}

const std::pair<int, int> kSizes[] = {{kChartWidth, kChartHeight}, {600, 480}, {300, 240}};

// docs/sweep-both.png's axes: pphi 0..150, dphi 0..25 (issue 20 read "2E" and "23" there).
TEST(TickLabelOcr, SweepOfPaper003) {
  if (!haveTesseract()) return;
  for (const auto& [w, h] : kSizes) {
    const Figure f = sweepFigure(sweepOf(0, 150, 200, 0, 25, 200),
                                 {"reaction-wheel pendulum", "pphi [1/s^2]", "dphi [1/s]"}, w, h);
    expectTickLabels(f, "sweep " + std::to_string(w) + "x" + std::to_string(h));
  }
}

// docs/chart-stick.png's axes (paper 001 Fig. 3): P 0.75..1.75, D 0..0.2.
TEST(TickLabelOcr, StickChart) {
  if (!haveTesseract()) return;
  for (const auto& [w, h] : kSizes) {
    const Figure f = stabilityChartFigure(chart(0.75, 1.75, 200, 0, 0.2, 200), {},
                                          {"stick", "P [N/rad]", "D [N s/rad]"}, w, h);
    expectTickLabels(f, "stick " + std::to_string(w) + "x" + std::to_string(h));
  }
}

// docs/chart-1.4.2.png's axes: negative gains, Px -30..0, Dx -10..0.
TEST(TickLabelOcr, NegativeGains) {
  if (!haveTesseract()) return;
  for (const auto& [w, h] : kSizes) {
    const Figure f = stabilityChartFigure(chart(-30, 0, 50, -10, 0, 50), {},
                                          {"model 1.4.2", "Px [N/m]", "Dx [N s/m]"}, w, h);
    expectTickLabels(f, "1.4.2 " + std::to_string(w) + "x" + std::to_string(h));
  }
}

// A step of 2.5 (0..15): labels need a decimal the old printer dropped ("2" for 2.5).
TEST(TickLabelOcr, QuarterSteps) {
  if (!haveTesseract()) return;
  Figure f(kChartWidth, kChartHeight);
  f.setX({"x", 0.0, 15.0});
  f.setY({"y", 0.0, 15.0});
  expectTickLabels(f, "0..15");
}

// The control: the OCR reads a whole label, and not a label whose last glyph is cut.
TEST(TickLabelOcr, ACutLabelIsCaught) {
  if (!haveTesseract()) return;
  Figure f(kChartWidth, kChartHeight);
  f.setX({"x", 0.0, 25.0});
  f.setY({"y", 0.0, 25.0});
  const Rendered r = f.render();
  int checked = 0;
  for (const TextBox& t : r.layout.texts) {
    if (t.role != TextBox::Role::YTick || t.text != "20") continue;
    const Crop c = cropOf(t, r.image);
    image::Image cut = r.image;
    // White over the right half of the last glyph.
    const double glyph = 0.5 * (t.x1 - t.x0);
    for (int y = c.y0; y < c.y1; ++y) {
      for (int x = static_cast<int>(t.x1 - 0.5 * glyph); x < c.x1; ++x) {
        std::fill(cut.pixel(x, y), cut.pixel(x, y) + 3, 255);
      }
    }
    EXPECT_EQ(ocr(page(r.image, {c})), std::vector<std::string>{"20"});
    EXPECT_NE(ocr(page(cut, {c})), std::vector<std::string>{"20"});
    ++checked;
  }
  EXPECT_EQ(checked, 1);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::figures
