#pragma once
// A small RGB raster for the analysis pictures: filled rectangles, thick lines, text (the
// stb_easy_font bitmap font from libstb-dev, scaled), saved as PNG with libpng.

#include <cstdint>
#include <string>
#include <vector>

namespace balance::app {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

class Canvas {
 public:
  Canvas(int width, int height, Rgb background);

  int width() const { return w_; }
  int height() const { return h_; }
  void set(int x, int y, Rgb c);
  Rgb get(int x, int y) const;
  // Pixels x0 <= x < x1, y0 <= y < y1 (clipped).
  void fill(int x0, int y0, int x1, int y1, Rgb c);
  void line(double x0, double y0, double x1, double y1, Rgb c, double width = 1.5);
  // Text with its top-left corner at (x, y), `scale` pixels per font unit; vertical text
  // reads bottom to top with its bottom-left corner at (x, y).
  void text(int x, int y, const std::string& s, Rgb c, int scale = 2, bool vertical = false);
  static int textWidth(const std::string& s, int scale = 2);
  static int textHeight(int scale = 2) { return 7 * scale; }

  // Throws std::runtime_error naming the file if it cannot be written.
  void savePng(const std::string& path) const;

 private:
  int w_, h_;
  std::vector<std::uint8_t> px_;
};

// A plot area mapping data coordinates to pixels.
struct PlotFrame {
  int left = 90, top = 40, right = 0, bottom = 0;  // pixel box (right, bottom exclusive)
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  double px(double x) const { return left + (x - x_lo) / (x_hi - x_lo) * (right - left); }
  double py(double y) const { return bottom - (y - y_lo) / (y_hi - y_lo) * (bottom - top); }
};

// Frame, ticks with values, axis labels and a title.
void drawAxes(Canvas& c, const PlotFrame& f, const std::string& x_label, const std::string& y_label,
              const std::string& title);

}  // namespace balance::app
