#include "app/chart_png.h"

#include <algorithm>
#include <cmath>

#include "app/canvas.h"

namespace balance::app {

namespace {

constexpr int kWidth = 900, kHeight = 700;

PlotFrame frameFor(double x_lo, double x_hi, double y_lo, double y_hi) {
  PlotFrame f;
  f.left = 110;
  f.top = 40;
  f.right = kWidth - 30;
  f.bottom = kHeight - 80;
  f.x_lo = x_lo;
  f.x_hi = x_hi;
  f.y_lo = y_lo;
  f.y_hi = y_hi;
  return f;
}

// Cell (i, j) covers half a grid step around its point.
void cellBox(const PlotFrame& f, int i, int j, int nx, int ny, int* x0, int* y0, int* x1, int* y1) {
  const double wx = (f.right - f.left) / static_cast<double>(nx),
               wy = (f.bottom - f.top) / static_cast<double>(ny);
  *x0 = f.left + static_cast<int>(std::floor(i * wx));
  *x1 = f.left + static_cast<int>(std::floor((i + 1) * wx));
  *y1 = f.bottom - static_cast<int>(std::floor(j * wy));
  *y0 = f.bottom - static_cast<int>(std::floor((j + 1) * wy));
}

Rgb countColour(int unstable, bool certified) {
  if (!certified) return {230, 120, 120};
  if (unstable == 0) return {70, 130, 70};
  if (unstable < 0) return {90, 90, 90};
  static const Rgb shades[] = {
      {215, 228, 240}, {190, 205, 225}, {165, 182, 210}, {145, 160, 195}, {125, 140, 180}};
  return shades[std::min(unstable - 1, 4)];
}

// Labels each connected region of equal value at its centroid, if it is large enough.
template <typename Value>
void labelRegions(Canvas& c, const PlotFrame& f, int nx, int ny, Value value, Rgb ink,
                  std::string (*text)(int)) {
  std::vector<int> seen(static_cast<std::size_t>(nx) * ny, 0);
  for (int j0 = 0; j0 < ny; ++j0) {
    for (int i0 = 0; i0 < nx; ++i0) {
      if (seen[j0 * nx + i0]) continue;
      const int v = value(i0, j0);
      std::vector<std::pair<int, int>> stack{{i0, j0}}, cells;
      seen[j0 * nx + i0] = 1;
      while (!stack.empty()) {
        auto [i, j] = stack.back();
        stack.pop_back();
        cells.push_back({i, j});
        const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int a = i + di[k], b = j + dj[k];
          if (a < 0 || b < 0 || a >= nx || b >= ny || seen[b * nx + a] || value(a, b) != v)
            continue;
          seen[b * nx + a] = 1;
          stack.push_back({a, b});
        }
      }
      if (cells.size() < static_cast<std::size_t>(std::max(4, nx * ny / 150))) continue;
      // The member cell nearest the centroid (the region may be non-convex).
      double cx = 0, cy = 0;
      for (auto [i, j] : cells) {
        cx += i;
        cy += j;
      }
      cx /= cells.size();
      cy /= cells.size();
      auto best = cells.front();
      for (auto p : cells) {
        if (std::hypot(p.first - cx, p.second - cy) < std::hypot(best.first - cx, best.second - cy))
          best = p;
      }
      int x0, y0, x1, y1;
      cellBox(f, best.first, best.second, nx, ny, &x0, &y0, &x1, &y1);
      const std::string t = text(v);
      c.text((x0 + x1) / 2 - Canvas::textWidth(t, 3) / 2, (y0 + y1) / 2 - Canvas::textHeight(3) / 2,
             t, ink, 3);
    }
  }
}

std::string countText(int v) {
  return v < 0 ? "inf" : std::to_string(v);
}

// Clips the segment to the frame (Liang-Barsky): false if nothing of it is inside. Curves are
// computed over a window wider than the frame, so lines such as the omega = 0 one have
// their end points outside it.
bool clipToFrame(const PlotFrame& f, double* ax, double* ay, double* bx, double* by) {
  const double dx = *bx - *ax, dy = *by - *ay;
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {*ax - f.left, f.right - *ax, *ay - f.top, f.bottom - *ay};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  const double x0 = *ax, y0 = *ay;
  *ax = x0 + t0 * dx;
  *ay = y0 + t0 * dy;
  *bx = x0 + t1 * dx;
  *by = y0 + t1 * dy;
  return true;
}

}  // namespace

void writeChartPng(const std::string& path, const sim::ChartResult& chart,
                   const std::vector<sim::DCurve>& curves, const PictureLabels& labels) {
  Canvas c(kWidth, kHeight, {255, 255, 255});
  const auto& first = chart.cells.front();
  const auto& last = chart.cells.back();
  const double hx = chart.x_n > 1 ? 0.5 * (last.x - first.x) / (chart.x_n - 1) : 0.5;
  const double hy = chart.y_n > 1 ? 0.5 * (last.y - first.y) / (chart.y_n - 1) : 0.5;
  const PlotFrame f = frameFor(first.x - hx, last.x + hx, first.y - hy, last.y + hy);
  for (int j = 0; j < chart.y_n; ++j) {
    for (int i = 0; i < chart.x_n; ++i) {
      const auto& cell = chart.at(i, j);
      int x0, y0, x1, y1;
      cellBox(f, i, j, chart.x_n, chart.y_n, &x0, &y0, &x1, &y1);
      c.fill(x0, y0, x1, y1, countColour(cell.unstable, cell.certified));
    }
  }
  labelRegions(
      c, f, chart.x_n, chart.y_n, [&](int i, int j) { return chart.at(i, j).unstable; },
      {20, 20, 20}, countText);
  for (const auto& curve : curves) {
    const Rgb ink = curve.zero_frequency ? Rgb{200, 30, 30} : Rgb{30, 60, 200};
    for (std::size_t k = 1; k < curve.points.size(); ++k) {
      const auto& a = curve.points[k - 1];
      const auto& b = curve.points[k];
      double ax = f.px(a.x), ay = f.py(a.y), bx = f.px(b.x), by = f.py(b.y);
      if (clipToFrame(f, &ax, &ay, &bx, &by)) c.line(ax, ay, bx, by, ink, 2.0);
    }
  }
  // White margins over anything drawn outside the frame.
  c.fill(0, 0, kWidth, f.top, {255, 255, 255});
  c.fill(0, f.bottom + 1, kWidth, kHeight, {255, 255, 255});
  c.fill(0, 0, f.left, kHeight, {255, 255, 255});
  c.fill(f.right + 1, 0, kWidth, kHeight, {255, 255, 255});
  drawAxes(c, f, labels.x, labels.y, labels.title);
  c.text(f.left, kHeight - 22,
         "numbers: unstable roots; dark: stable; blue: D-curves (omega > 0), red: omega = 0",
         {60, 60, 60}, 1);
  c.savePng(path);
}

void writeSweepPng(const std::string& path, const sim::SweepResult& sweep,
                   const PictureLabels& labels) {
  Canvas c(kWidth, kHeight, {255, 255, 255});
  const auto& first = sweep.cells.front();
  const auto& last = sweep.cells.back();
  const double hx = sweep.x_n > 1 ? 0.5 * (last.x - first.x) / (sweep.x_n - 1) : 0.5;
  const double hy = sweep.y_n > 1 ? 0.5 * (last.y - first.y) / (sweep.y_n - 1) : 0.5;
  const PlotFrame f = frameFor(first.x - hx, last.x + hx, first.y - hy, last.y + hy);
  for (int j = 0; j < sweep.y_n; ++j) {
    for (int i = 0; i < sweep.x_n; ++i) {
      const auto& cell = sweep.at(i, j);
      Rgb col{255, 255, 255};
      switch (cell.cls) {
        case sim::SweepClass::Rest:
          col = {40, 120, 60};
          break;
        case sim::SweepClass::Bounded:
          col = {150, 215, 150};
          break;
        case sim::SweepClass::Transient:
          col = {170, 170, 170};
          break;
        case sim::SweepClass::Falls:
          col = {255, 255, 255};
          break;
      }
      int x0, y0, x1, y1;
      cellBox(f, i, j, sweep.x_n, sweep.y_n, &x0, &y0, &x1, &y1);
      c.fill(x0, y0, x1, y1, col);
    }
  }
  // The linear boundary: cell edges between radius < 1 and >= 1.
  const Rgb green{0, 140, 0};
  for (int j = 0; j < sweep.y_n; ++j) {
    for (int i = 0; i < sweep.x_n; ++i) {
      const bool s = sweep.at(i, j).radius < 1.0;
      int x0, y0, x1, y1;
      cellBox(f, i, j, sweep.x_n, sweep.y_n, &x0, &y0, &x1, &y1);
      if (i + 1 < sweep.x_n && (sweep.at(i + 1, j).radius < 1.0) != s)
        c.line(x1, y0, x1, y1, green, 2.5);
      if (j + 1 < sweep.y_n && (sweep.at(i, j + 1).radius < 1.0) != s)
        c.line(x0, y0, x1, y0, green, 2.5);
    }
  }
  drawAxes(c, f, labels.x, labels.y, labels.title);
  c.text(f.left, kHeight - 22,
         "dark green: decays to rest; light green: bounded oscillation; grey: transient "
         "stabilization; white: falls; "
         "line: linear boundary",
         {60, 60, 60}, 1);
  c.savePng(path);
}

}  // namespace balance::app
