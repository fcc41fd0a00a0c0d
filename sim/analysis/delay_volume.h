#pragma once
// A (gain, gain, delay) volume: the stability chart (sim/analysis/stability_chart.h) at N
// reaction delays tau_0 < ... < tau_{N-1}, the stable region's area at each, and at every
// (x, y) grid point its critical delay: the largest grid delay at which the point is stable,
// refined by bisection towards the next grid delay (where it is unstable) to `tolerance`.
//
// Stability may switch back and forth along the delay (stability switches): the critical
// delay is the end of the last stable stretch the grid sees, and `mask` keeps every delay's
// verdict. A point stable at the last delay has critical delay >= tau_{N-1} (`beyond`); one
// stable at no delay has none (NaN). Bisection steps are analysed from scratch
// (sim/analysis/spectrum.h) and count as stable only when certified with no unstable root.
// The delay varied is the kernel's tau (discrete delay or the gamma kernel's mode); a dead
// time stays as it is.

#include <string>
#include <vector>

#include "sim/analysis/stability_chart.h"

namespace balance::sim {

struct VolumeSpec {
  ChartSpec chart;            // its delay.tau is replaced by each of the delays
  double lo = 0.0, hi = 0.0;  // s, delays lo..hi, n of them (lo alone if n = 1)
  int n = 2;
  double tolerance = 1e-4;  // s, bisection of the critical delay; 0: the grid delay itself
  double delay(int k) const { return n == 1 ? lo : lo + (hi - lo) * k / (n - 1); }
};

struct VolumeCell {
  double x = 0.0, y = 0.0;
  std::string mask;       // '1' stable / '0' not, one per delay
  double critical = 0.0;  // s; NaN when stable at no delay
  bool beyond = false;    // stable at the last delay: critical >= delays.back()
};

struct VolumeResult {
  std::vector<double> delays;       // s
  std::vector<int> stable_points;   // per delay (of the computed rows)
  std::vector<double> stable_area;  // per delay: stable points x the area a grid point stands for
  std::vector<VolumeCell> cells;    // row-major, y outer (only the shard's rows filled)
  int x_n = 0, y_n = 0;
  int continued = 0;  // chart points certified by continuation, over all delays
};

VolumeResult delayVolume(const VolumeSpec& spec);

}  // namespace balance::sim
