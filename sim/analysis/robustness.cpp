#include "sim/analysis/robustness.h"

#include <algorithm>
#include <cmath>

#include "sim/rng.h"

namespace balance::sim {

namespace {

// Largest t in [0, 1] with stable(t) for every smaller scanned t, refined by bisection.
double firstLoss(const std::function<bool(double)>& stable) {
  double last_ok = 0.0;
  for (double t = 1e-9; t <= 1.0; t *= 2.0) {
    if (!stable(t)) {
      double lo = last_ok, hi = t;
      for (int i = 0; i < 40 && hi - lo > 1e-3 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (stable(mid) ? lo : hi) = mid;
      }
      return lo;
    }
    last_ok = t;
  }
  return 1.0;
}

}  // namespace

Robustness gainRobustness(const Gains& g, const std::vector<GainAxis>& gains,
                          const StabilityTest& stable, int directions, std::uint64_t seed) {
  Robustness r;
  r.stable = stable(g);
  if (!r.stable) return r;
  for (const auto& ax : gains) {
    GainTolerance t;
    t.gain = ax.name;
    t.value = gainValue(g, ax);
    const auto along = [&](double sign) {
      return [&, sign](double s) {
        Gains p = g;
        gainRef(p, ax) = t.value * (1.0 + sign * s);
        return stable(p);
      };
    };
    t.hi = firstLoss(along(1.0));
    t.lo = -firstLoss(along(-1.0));
    r.per_gain.push_back(t);
  }
  Rng rng(seed);
  std::vector<double> radii;
  for (int k = 0; k < directions; ++k) {
    std::vector<double> u(gains.size());
    double n2 = 0.0;
    for (double& x : u) {
      x = rng.normal();
      n2 += x * x;
    }
    for (double& x : u) x /= std::sqrt(n2);
    radii.push_back(firstLoss([&](double s) {
      Gains p = g;
      for (std::size_t i = 0; i < gains.size(); ++i)
        gainRef(p, gains[i]) = gainValue(g, gains[i]) * (1.0 + s * u[i]);
      return stable(p);
    }));
  }
  r.directions = directions;
  if (!radii.empty()) {
    std::sort(radii.begin(), radii.end());
    r.min_radius = radii.front();
    r.median_radius = radii[radii.size() / 2];
  }
  return r;
}

}  // namespace balance::sim
