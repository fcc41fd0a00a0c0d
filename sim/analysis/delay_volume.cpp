#include "sim/analysis/delay_volume.h"

#include <cmath>
#include <limits>

#include "sim/parallel.h"
#include "sim/spec_error.h"

namespace balance::sim {

namespace {

bool stableCell(const ChartCell& c) {
  return c.certified && c.unstable == 0 && !c.on_boundary;
}

bool stableAt(const ChartSpec& s, const Characteristic& reduced, double x, double y, double tau) {
  Gains g = s.fixed;
  gainRef(g, s.x.gain) = s.x.gain.scale * x;
  gainRef(g, s.y.gain) = s.y.gain.scale * y;
  LoopDelay d = s.delay;
  d.tau = tau;
  SpectrumOptions o = s.spectrum;
  o.clusters = false;
  const Spectrum sp = rightmostRoots(closedLoop(reduced, g, d), o);
  return sp.certified && sp.unstable == 0 && !sp.on_axis;
}

}  // namespace

VolumeResult delayVolume(const VolumeSpec& v) {
  if (v.n < 1 || !(v.lo > 0.0) || !(v.hi >= v.lo) || (v.n > 1 && !(v.hi > v.lo)))
    throw SpecError("delay volume: delays must be > 0, increasing, at least one");
  if (v.chart.sampling) throw SpecError("delay volume: analogue control only");
  VolumeResult out;
  out.x_n = v.chart.x.n;
  out.y_n = v.chart.y.n;
  const std::size_t points = static_cast<std::size_t>(out.x_n) * out.y_n;
  out.cells.resize(points);
  std::vector<ChartResult> charts;
  for (int k = 0; k < v.n; ++k) {
    out.delays.push_back(v.delay(k));
    ChartSpec s = v.chart;
    s.delay.tau = out.delays.back();
    charts.push_back(stabilityChart(s));
    out.continued += charts.back().continued;
  }
  const Characteristic& reduced = charts.front().reduced;
  const double dx = out.x_n > 1 ? (v.chart.x.hi - v.chart.x.lo) / (out.x_n - 1) : 1.0;
  const double dy = out.y_n > 1 ? (v.chart.y.hi - v.chart.y.lo) / (out.y_n - 1) : 1.0;
  out.stable_points.assign(static_cast<std::size_t>(v.n), 0);
  std::vector<int> rows;
  for (int j = v.chart.shard; j < out.y_n; j += v.chart.shards) rows.push_back(j);
  parallelFor(static_cast<int>(rows.size()), v.chart.threads, [&](int r) {
    const int j = rows[static_cast<std::size_t>(r)];
    for (int i = 0; i < out.x_n; ++i) {
      const std::size_t at = static_cast<std::size_t>(j) * out.x_n + i;
      VolumeCell& c = out.cells[at];
      c.x = charts.front().cells[at].x;
      c.y = charts.front().cells[at].y;
      int last = -1;
      for (int k = 0; k < v.n; ++k) {
        const bool st = stableCell(charts[static_cast<std::size_t>(k)].cells[at]);
        c.mask.push_back(st ? '1' : '0');
        if (st) last = k;
      }
      if (last < 0) {
        c.critical = std::numeric_limits<double>::quiet_NaN();
      } else if (last == v.n - 1) {
        c.critical = out.delays.back();
        c.beyond = true;
      } else {
        // Stable at delays[last], not at delays[last + 1]: bisect between them.
        double lo = out.delays[static_cast<std::size_t>(last)];
        double hi = out.delays[static_cast<std::size_t>(last) + 1];
        while (v.tolerance > 0.0 && hi - lo > v.tolerance) {
          const double mid = 0.5 * (lo + hi);
          (stableAt(v.chart, reduced, c.x, c.y, mid) ? lo : hi) = mid;
        }
        c.critical = lo;
      }
    }
  });
  for (int j : rows) {
    for (int i = 0; i < out.x_n; ++i) {
      const auto& c = out.cells[static_cast<std::size_t>(j) * out.x_n + i];
      for (int k = 0; k < v.n; ++k)
        out.stable_points[static_cast<std::size_t>(k)] += c.mask[k] == '1';
    }
  }
  for (int n : out.stable_points) out.stable_area.push_back(n * dx * dy);
  return out;
}

}  // namespace balance::sim
