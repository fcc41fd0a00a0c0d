#include "app/canvas.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

namespace balance::app {

Canvas::Canvas(int width, int height, Rgb bg)
    : w_(width), h_(height), px_(static_cast<std::size_t>(width) * height * 3) {
  for (std::size_t i = 0; i < px_.size(); i += 3) {
    px_[i] = bg.r;
    px_[i + 1] = bg.g;
    px_[i + 2] = bg.b;
  }
}

void Canvas::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
  const std::size_t i = (static_cast<std::size_t>(y) * w_ + x) * 3;
  px_[i] = c.r;
  px_[i + 1] = c.g;
  px_[i + 2] = c.b;
}

Rgb Canvas::get(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * w_ + x) * 3;
  return {px_[i], px_[i + 1], px_[i + 2]};
}

void Canvas::fill(int x0, int y0, int x1, int y1, Rgb c) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, w_);
  y1 = std::min(y1, h_);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) set(x, y, c);
  }
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb c, double width) {
  // A disc of the line's width stamped along it (cheap and clean enough for charts).
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(len * 2)));
  const double r = 0.5 * width;
  for (int k = 0; k <= steps; ++k) {
    const double x = x0 + (x1 - x0) * k / steps, y = y0 + (y1 - y0) * k / steps;
    for (int yy = static_cast<int>(std::floor(y - r)); yy <= static_cast<int>(std::ceil(y + r));
         ++yy) {
      for (int xx = static_cast<int>(std::floor(x - r)); xx <= static_cast<int>(std::ceil(x + r));
           ++xx) {
        if (std::hypot(xx + 0.5 - x, yy + 0.5 - y) <= r) set(xx, yy, c);
      }
    }
  }
}

int Canvas::textWidth(const std::string& s, int scale) {
  std::string copy = s;
  return stb_easy_font_width(copy.data()) * scale;
}

void Canvas::text(int x, int y, const std::string& s, Rgb c, int scale, bool vertical) {
  std::vector<char> buf(s.size() * 300 + 64);
  std::string copy = s;
  const int quads =
      stb_easy_font_print(0, 0, copy.data(), nullptr, buf.data(), static_cast<int>(buf.size()));
  const float* v = reinterpret_cast<const float*>(buf.data());
  for (int q = 0; q < quads; ++q) {
    // Each vertex: x, y, z (floats) and a 4-byte colour: 4 floats; a quad is 4 vertices.
    const float* quad = v + q * 16;
    const float qx0 = quad[0], qy0 = quad[1], qx1 = quad[8], qy1 = quad[9];
    const int ax0 = static_cast<int>(std::lround(qx0 * scale)),
              ay0 = static_cast<int>(std::lround(qy0 * scale));
    const int ax1 = static_cast<int>(std::lround(qx1 * scale)),
              ay1 = static_cast<int>(std::lround(qy1 * scale));
    if (!vertical) {
      fill(x + ax0, y + ay0, x + ax1, y + ay1, c);
    } else {
      // Rotate by -90 degrees: font x goes up, font y goes right.
      fill(x + ay0, y - ax1, x + ay1, y - ax0, c);
    }
  }
}

void Canvas::savePng(const std::string& path) const {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error("cannot write '" + path + "'");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    throw std::runtime_error("writing PNG '" + path + "' failed");
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(w_), static_cast<png_uint_32>(h_), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  for (int y = 0; y < h_; ++y) {
    png_write_row(png, const_cast<png_bytep>(px_.data() + static_cast<std::size_t>(y) * w_ * 3));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) throw std::runtime_error("writing PNG '" + path + "' failed");
}

namespace {

std::string tickLabel(double v, double step) {
  char b[32];
  const int digits = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  // A tick at zero may be -0 (ceil of a tiny negative number): print it as 0.
  std::snprintf(b, sizeof b, "%.*f", std::min(digits, 6), std::abs(v) < 1e-9 * step ? 0.0 : v);
  return b;
}

double niceStep(double span, int target) {
  const double raw = span / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

}  // namespace

void drawAxes(Canvas& c, const PlotFrame& f, const std::string& x_label, const std::string& y_label,
              const std::string& title) {
  const Rgb ink{20, 20, 20};
  c.line(f.left, f.top, f.right, f.top, ink, 1.5);
  c.line(f.left, f.bottom, f.right, f.bottom, ink, 1.5);
  c.line(f.left, f.top, f.left, f.bottom, ink, 1.5);
  c.line(f.right, f.top, f.right, f.bottom, ink, 1.5);
  const double sx = niceStep(f.x_hi - f.x_lo, 6), sy = niceStep(f.y_hi - f.y_lo, 6);
  for (double x = std::ceil(f.x_lo / sx - 1e-9) * sx; x <= f.x_hi + 1e-9 * sx; x += sx) {
    const double p = f.px(x);
    c.line(p, f.bottom, p, f.bottom + 6, ink, 1.2);
    const std::string t = tickLabel(x, sx);
    c.text(static_cast<int>(p) - Canvas::textWidth(t) / 2, f.bottom + 10, t, ink);
  }
  for (double y = std::ceil(f.y_lo / sy - 1e-9) * sy; y <= f.y_hi + 1e-9 * sy; y += sy) {
    const double p = f.py(y);
    c.line(f.left - 6, p, f.left, p, ink, 1.2);
    const std::string t = tickLabel(y, sy);
    c.text(f.left - 10 - Canvas::textWidth(t), static_cast<int>(p) - Canvas::textHeight() / 2, t,
           ink);
  }
  c.text((f.left + f.right) / 2 - Canvas::textWidth(x_label) / 2, f.bottom + 34, x_label, ink);
  c.text(18, (f.top + f.bottom) / 2 + Canvas::textWidth(y_label) / 2, y_label, ink, 2, true);
  c.text((f.left + f.right) / 2 - Canvas::textWidth(title) / 2, 12, title, ink);
}

}  // namespace balance::app
