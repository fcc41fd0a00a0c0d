#include "figures/stability_figures.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace balance::figures {

namespace {

// A chart cell whose count the argument principle could not certify.
constexpr int kUncertified = INT_MIN;
// Counts from this one up share the lightest shade.
constexpr int kShades = 5;

Color countColor(int v) {
  if (v == kUncertified) return Color::rgb8(230, 120, 120);
  if (v == 0) return Color::rgb8(70, 130, 70);
  if (v < 0) return Color::rgb8(90, 90, 90);
  static const Color shades[kShades] = {Color::rgb8(215, 228, 240), Color::rgb8(190, 205, 225),
                                        Color::rgb8(165, 182, 210), Color::rgb8(145, 160, 195),
                                        Color::rgb8(125, 140, 180)};
  return shades[std::min(v, kShades) - 1];
}

std::string countText(int v) {
  if (v == kUncertified) return "";
  return v < 0 ? "inf" : std::to_string(v);
}

std::string countLegend(int v, bool digital) {
  const std::string what = digital ? "unstable multipliers" : "unstable roots";
  if (v == kUncertified) return "not certified";
  if (v == 0) return "stable (0 " + what + ")";
  if (v < 0) return "infinitely many " + what + " (advanced)";
  if (v >= kShades) return std::to_string(kShades) + " or more " + what;
  if (v == 1) return digital ? "1 unstable multiplier" : "1 unstable root";
  return std::to_string(v) + " " + what;
}

template <typename Cells>
Grid gridOf(const Cells& cells, int nx, int ny) {
  if (cells.empty() || nx < 1 || ny < 1) throw std::invalid_argument("figure: an empty grid");
  const auto& first = cells.front();
  const auto& last = cells.back();
  return Grid::centredOn(nx, ny, first.x, last.x, first.y, last.y);
}

Figure axesFor(const Grid& g, const PictureLabels& labels, int width, int height) {
  Figure f(width, height);
  f.setTitle(labels.title);
  f.setX({labels.x, g.x_lo, g.x_hi});
  f.setY({labels.y, g.y_lo, g.y_hi});
  return f;
}

Color sweepColor(sim::SweepClass c) {
  switch (c) {
    case sim::SweepClass::Rest:
      return Color::rgb8(40, 120, 60);
    case sim::SweepClass::Bounded:
      return Color::rgb8(150, 215, 150);
    case sim::SweepClass::Transient:
      return Color::rgb8(170, 170, 170);
    case sim::SweepClass::Falls:
      break;
  }
  return kWhite;
}

}  // namespace

Figure stabilityChartFigure(const sim::ChartResult& chart, const std::vector<sim::DCurve>& curves,
                            const PictureLabels& labels, int width, int height) {
  const Grid g = gridOf(chart.cells, chart.x_n, chart.y_n);
  Figure f = axesFor(g, labels, width, height);
  RegionLayer regions;
  regions.grid = g;
  regions.values.reserve(chart.cells.size());
  // Legend order: stable, then by count, then infinitely many, then not certified.
  auto order = [](int a, int b) {
    auto key = [](int v) { return v == kUncertified ? INT_MAX : v < 0 ? INT_MAX - 1 : v; };
    return key(a) < key(b);
  };
  std::set<int, decltype(order)> present(order);
  for (const auto& c : chart.cells) {
    const int v = c.certified ? c.unstable : kUncertified;
    regions.values.push_back(v);
    present.insert(c.certified && c.unstable > kShades ? kShades : v);
  }
  regions.color = countColor;
  regions.label = countText;
  for (int v : present) {
    regions.legend.push_back(
        {LegendEntry::Mark::Swatch, countColor(v), countLegend(v, chart.digital), std::nullopt});
  }
  f.add(std::move(regions));
  const Color blue = Color::rgb8(30, 60, 200), red = Color::rgb8(200, 30, 30);
  for (const auto& curve : curves) {
    LineLayer line;
    line.color = curve.zero_frequency ? red : blue;
    line.width = 2.0;
    line.legend = curve.zero_frequency ? "D-curve, \u03c9 = 0" : "D-curves, \u03c9 > 0";
    for (const auto& p : curve.points) line.points.push_back({p.x, p.y});
    f.add(std::move(line));
  }
  f.setNote(chart.digital ? "numbers: multipliers outside the unit circle in each region"
                          : "numbers: roots in the right half-plane in each region");
  return f;
}

Figure sweepFigure(const sim::SweepResult& sweep, const PictureLabels& labels, int width,
                   int height) {
  const Grid g = gridOf(sweep.cells, sweep.x_n, sweep.y_n);
  Figure f = axesFor(g, labels, width, height);
  RegionLayer classes;
  classes.grid = g;
  for (const auto& c : sweep.cells) classes.values.push_back(static_cast<int>(c.cls));
  classes.color = [](int v) { return sweepColor(static_cast<sim::SweepClass>(v)); };
  const std::pair<sim::SweepClass, const char*> names[] = {
      {sim::SweepClass::Rest, "decays to rest"},
      {sim::SweepClass::Bounded, "bounded oscillation"},
      {sim::SweepClass::Transient, "transient stabilization"},
      {sim::SweepClass::Falls, "falls"}};
  for (const auto& [cls, text] : names) {
    classes.legend.push_back({LegendEntry::Mark::Swatch, sweepColor(cls), text, std::nullopt});
  }
  f.add(std::move(classes));
  // The linear boundary: the cell edges between spectral radius < 1 and >= 1.
  LineLayer boundary;
  boundary.color = Color::rgb8(0, 140, 0);
  boundary.width = 2.5;
  boundary.legend = "linear stability boundary (spectral radius 1)";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto segment = [&](double x0, double y0, double x1, double y1) {
    boundary.points.insert(boundary.points.end(), {{x0, y0}, {x1, y1}, {nan, nan}});
  };
  for (int j = 0; j < sweep.y_n; ++j) {
    for (int i = 0; i < sweep.x_n; ++i) {
      const bool s = sweep.at(i, j).radius < 1.0;
      const double x0 = g.x_lo + i * g.dx(), x1 = x0 + g.dx();
      const double y0 = g.y_lo + j * g.dy(), y1 = y0 + g.dy();
      if (i + 1 < sweep.x_n && (sweep.at(i + 1, j).radius < 1.0) != s) segment(x1, y0, x1, y1);
      if (j + 1 < sweep.y_n && (sweep.at(i, j + 1).radius < 1.0) != s) segment(x0, y1, x1, y1);
    }
  }
  f.add(std::move(boundary));
  return f;
}

Figure criticalDelayFigure(const sim::VolumeResult& volume, const PictureLabels& labels, int width,
                           int height) {
  const Grid g = gridOf(volume.cells, volume.x_n, volume.y_n);
  Figure f = axesFor(g, labels, width, height);
  HeatMapLayer map;
  map.grid = g;
  map.lo = volume.delays.front();
  map.hi = volume.delays.back() > map.lo ? volume.delays.back() : map.lo + 1.0;
  map.legend = "critical delay (s)";
  for (const auto& c : volume.cells) map.values.push_back(c.critical);
  f.add(std::move(map));
  // The cells still stable at the last delay: their critical delay is only a lower bound.
  ScatterLayer beyond;
  beyond.color = kWhite;
  beyond.radius = 1.5;
  beyond.legend = "stable at the last delay (critical delay beyond the range)";
  for (const auto& c : volume.cells) {
    if (c.beyond) beyond.points.push_back({c.x, c.y});
  }
  if (!beyond.points.empty()) f.add(std::move(beyond));
  f.setNote("empty: stable at no delay of the grid");
  return f;
}

}  // namespace balance::figures
