#include "figures/time_series.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace balance::figures {

namespace {

// Distinct colours for event kinds (Okabe-Ito, colour-blind safe), in order of appearance.
constexpr Color kMarkColors[] = {Color::rgb8(230, 159, 0),  Color::rgb8(0, 158, 115),
                                 Color::rgb8(213, 94, 0),   Color::rgb8(204, 121, 167),
                                 Color::rgb8(86, 180, 233), Color::rgb8(240, 228, 66),
                                 Color::rgb8(120, 120, 120)};

// How far beyond the data a limit may lie and still set the scale: a limit 4x the largest
// value would flatten the signal to a line, so it is named in the legend instead.
constexpr double kLimitReach = 4.0;

// The limits worth drawing: within kLimitReach of the largest finite |value|.
std::vector<double> visibleLimits(const TimePanel& p) {
  double peak = 0.0;
  for (const Series& s : p.series) {
    for (const Point& q : s.points) {
      if (std::isfinite(q.y)) peak = std::max(peak, std::abs(q.y));
    }
  }
  std::vector<double> out;
  for (double l : p.limits) {
    if (std::isfinite(l) && std::abs(l) <= kLimitReach * peak) out.push_back(l);
  }
  return out;
}

// The panel's value range: every finite value and visible limit, 5% margin; a flat signal
// gets +-1.
std::pair<double, double> range(const TimePanel& given) {
  TimePanel p = given;
  p.limits = visibleLimits(given);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : p.series) {
    for (const Point& q : s.points) {
      if (!std::isfinite(q.y)) continue;
      lo = std::min(lo, q.y);
      hi = std::max(hi, q.y);
    }
  }
  for (double l : p.limits) {
    if (!std::isfinite(l)) continue;
    lo = std::min(lo, l);
    hi = std::max(hi, l);
  }
  if (!(lo <= hi)) return {-1.0, 1.0};
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) return {lo - 1.0, hi + 1.0};
  const double m = 0.05 * (hi - lo);
  return {lo - m, hi + m};
}

}  // namespace

Page timeSeriesPage(const std::string& title, const std::vector<TimePanel>& given,
                    const std::vector<TimeMark>& marks, double t0, double t1, int width,
                    int panel_height) {
  std::vector<TimePanel> panels = given;
  if (panels.empty()) panels.push_back({"(no samples)", {}, {}});
  if (!(t1 > t0)) t1 = t0 + 1.0;
  std::map<std::string, Color> kind_color;
  for (const TimeMark& m : marks) {
    if (!kind_color.count(m.kind)) {
      kind_color[m.kind] = kMarkColors[kind_color.size() % std::size(kMarkColors)];
    }
  }
  Page page(width);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const TimePanel& p = panels[i];
    const bool last = i + 1 == panels.size();
    Figure f(width, panel_height + (last && !marks.empty() ? 30 : 0) + (i == 0 ? 30 : 0));
    if (i == 0) f.setTitle(title);
    f.setX({"t [s]", t0, t1});
    const auto [lo, hi] = range(p);
    f.setY({p.y_label, lo, hi});
    const std::vector<double> limits = visibleLimits(p);
    for (const double l : limits) {
      f.add(LineLayer{{{t0, l}, {t1, l}}, Color::rgb8(200, 30, 30), 2.0, true, ""});
    }
    if (!limits.empty()) {
      f.addLegend({LegendEntry::Mark::Line, Color::rgb8(200, 30, 30), "failure limit", {}});
    } else if (!p.limits.empty()) {
      double far = 0.0;
      for (double l : p.limits) far = std::max(far, std::abs(l));
      char text[64];
      std::snprintf(text, sizeof text, "failure limit +-%g (off scale)", far);
      f.addLegend({LegendEntry::Mark::Line, Color::rgb8(200, 30, 30), text, {}});
    }
    for (const TimeMark& m : marks) {
      f.add(LineLayer{{{m.t, lo}, {m.t, hi}}, kind_color[m.kind], 1.5, false, ""});
    }
    for (const Series& s : p.series) {
      f.add(LineLayer{s.points, s.color, 1.3, s.dashed, s.legend});
    }
    if (last) {
      for (const auto& [kind, color] : kind_color) {
        f.addLegend({LegendEntry::Mark::Line, color, "event: " + kind, {}});
      }
    }
    page.add(std::move(f));
  }
  return page;
}

std::vector<Point> decimate(const std::vector<double>& t, const std::vector<double>& v,
                            std::size_t buckets) {
  const std::size_t n = std::min(t.size(), v.size());
  std::vector<Point> out;
  if (buckets == 0 || n <= 3 * buckets) {
    for (std::size_t i = 0; i < n; ++i) out.push_back({t[i], v[i]});
    return out;
  }
  const double nan = std::nan("");
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t a = b * n / buckets, e = (b + 1) * n / buckets;
    std::size_t lo = a, hi = a;
    bool gap = false;
    for (std::size_t i = a; i < e; ++i) {
      if (std::isnan(v[i])) {
        gap = true;
        continue;
      }
      if (std::isnan(v[lo]) || v[i] < v[lo]) lo = i;
      if (std::isnan(v[hi]) || v[i] > v[hi]) hi = i;
    }
    out.push_back({t[a], v[a]});
    for (const std::size_t i : {std::min(lo, hi), std::max(lo, hi)}) {
      if (i != a) out.push_back({t[i], v[i]});
    }
    if (gap) out.push_back({t[e - 1], nan});
  }
  out.push_back({t[n - 1], v[n - 1]});
  return out;
}

}  // namespace balance::figures
