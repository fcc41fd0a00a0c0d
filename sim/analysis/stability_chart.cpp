#include "sim/analysis/stability_chart.h"

#include <cmath>

#include "sim/analysis/sampled_map.h"
#include "sim/analysis/state_space.h"
#include "sim/parallel.h"
#include "sim/spec_error.h"

namespace balance::sim {

std::vector<std::string> activeGains(const Plant& plant, Actuation a, const Gains& fixed,
                                     const std::vector<GainAxis>& axes) {
  std::vector<std::string> out;
  for (const auto& info : gainTable(plant, a)) {
    if (info.alias) continue;
    bool active = (info.order == 0 ? fixed.P : fixed.D)[info.coordinate] != 0.0;
    for (const auto& ax : axes)
      active = active || (ax.coordinate == info.coordinate && ax.order == info.order);
    if (active) out.push_back(info.name);
  }
  return out;
}

namespace {

void analogueCell(const ChartSpec& s, const Characteristic& ch, ChartCell& c) {
  Gains g = s.fixed;
  gainRef(g, s.x.gain) = s.x.gain.scale * c.x;
  gainRef(g, s.y.gain) = s.y.gain.scale * c.y;
  SpectrumOptions o = s.spectrum;
  o.clusters = false;
  const Spectrum sp = rightmostRoots(closedLoop(ch, g, s.delay), o);
  c.type = sp.type;
  c.abscissa = sp.abscissa;
  c.unstable = sp.unstable;
  c.certified = sp.certified;
  c.on_boundary = sp.on_axis;
  c.rejected = sp.rejected;
  if (!sp.roots.empty()) c.rightmost = sp.roots.front().lambda;
}

struct DigitalSetup {
  StateSpace ss;
  std::vector<int> keep;  // plant-state indices kept after dropping unobserved components
};

}  // namespace

ChartResult stabilityChart(const ChartSpec& s) {
  if (s.x.n < 1 || s.y.n < 1) throw SpecError("a chart needs at least one grid point per axis");
  ChartResult r;
  r.x_n = s.x.n;
  r.y_n = s.y.n;
  r.digital = s.sampling.has_value();
  r.cells.resize(static_cast<std::size_t>(s.x.n) * s.y.n);
  for (int j = 0; j < s.y.n; ++j) {
    for (int i = 0; i < s.x.n; ++i) {
      auto& c = r.cells[static_cast<std::size_t>(j) * s.x.n + i];
      c.x = s.x.value(i);
      c.y = s.y.value(j);
    }
  }
  if (s.plant == nullptr) throw SpecError("stability chart: no plant");
  const std::vector<std::string> active =
      activeGains(*s.plant, s.actuation, s.fixed, {s.x.gain, s.y.gain});
  r.reduced = s.ch.reduced(active);
  r.removed_zero_roots = r.reduced.removed_zero_roots;

  // Digital: the plant's map is the same at every point but for K.
  StateSpace ss;
  double T = 0.0;
  int d = 0;
  if (r.digital) {
    T = s.sampling->period;
    d = s.sampling->delay_steps;
    if (!(T > 0.0) || d < 0)
      throw SpecError("sampling period must be > 0 and the delay >= 0 periods");
    ss = stateSpace(*s.plant, s.actuation, s.servo);
    Gains pattern = s.fixed;  // which components any grid point reads
    gainRef(pattern, s.x.gain) = 1.0;
    gainRef(pattern, s.y.gain) = 1.0;
    Eigen::RowVectorXd K = feedbackRow(ss, *s.plant, pattern);
    r.removed_zero_roots = dropUnobserved(ss, K);
  }
  parallelFor(s.y.n, s.threads, [&](int j) {
    for (int i = 0; i < s.x.n; ++i) {
      auto& c = r.cells[static_cast<std::size_t>(j) * s.x.n + i];
      if (!r.digital) {
        analogueCell(s, r.reduced, c);
        continue;
      }
      Gains g = s.fixed;
      gainRef(g, s.x.gain) = s.x.gain.scale * c.x;
      gainRef(g, s.y.gain) = s.y.gain.scale * c.y;
      const Eigen::RowVectorXd K = feedbackRow(ss, *s.plant, g);
      const Multipliers m = multipliers(sampledMap(ss, K, T, d).G);
      c.radius = m.radius;
      c.abscissa = std::log(m.radius) / T;
      c.rightmost = m.z.front();
      c.unstable = 0;
      for (const auto& z : m.z) {
        const double a = std::abs(z);
        if (std::abs(a - 1.0) <= 1e-9) {
          c.on_boundary = true;
        } else if (a > 1.0) {
          ++c.unstable;
        }
      }
    }
  });
  return r;
}

}  // namespace balance::sim
