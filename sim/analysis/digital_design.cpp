#include "sim/analysis/digital_design.h"

#include <cmath>
#include <limits>

#include "sim/analysis/multiple_root.h"
#include "sim/analysis/sampled_map.h"
#include "sim/analysis/state_space.h"

namespace balance::sim {

namespace {

struct Setup {
  StateSpace ss;
  std::vector<GainAxis> gains;
};

Setup setupFor(const Plant& plant, Actuation a, const std::vector<std::string>& active) {
  Setup st;
  st.ss = stateSpace(plant, a);
  Gains pattern;
  for (const auto& name : active) {
    const GainAxis ax = gainAxis(plant, a, name);
    st.gains.push_back(ax);
    gainRef(pattern, ax) = 1.0;
  }
  Eigen::RowVectorXd K = feedbackRow(st.ss, plant, pattern);
  dropUnobserved(st.ss, K);
  return st;
}

double radiusAt(const Setup& st, const Plant& plant, const Gains& g, const Sampling& s) {
  const Eigen::RowVectorXd K = feedbackRow(st.ss, plant, g);
  return multipliers(sampledMap(st.ss, K, s.period, s.delay_steps).G).radius;
}

}  // namespace

DigitalCharacteristic digitalCharacteristic(const Plant& plant, Actuation a,
                                            const std::vector<std::string>& active,
                                            const Sampling& s) {
  const Setup st = setupFor(plant, a, active);
  DigitalCharacteristic dc;
  dc.gains = st.gains;
  dc.dropped = stateSpace(plant, a).size() - st.ss.size();
  const auto charpoly = [&](const Gains& g) {
    return characteristicPolynomial(
        sampledMap(st.ss, feedbackRow(st.ss, plant, g), s.period, s.delay_steps).G);
  };
  dc.p0 = charpoly(Gains{});
  for (const auto& ax : st.gains) {
    Gains unit;
    gainRef(unit, ax) = 1.0;
    dc.b.push_back(charpoly(unit) - dc.p0);
  }
  return dc;
}

DigitalBest bestDigital(const Plant& plant, Actuation a, const std::vector<std::string>& active,
                        const Sampling& s, const SearchOptions& o) {
  const Setup st = setupFor(plant, a, active);
  const DigitalCharacteristic dc = digitalCharacteristic(plant, a, active, s);
  const int m = static_cast<int>(dc.b.size());
  DigitalBest best;
  // Trim rounding noise above degree m - 1 in the basis (b_g has degree < m when structured).
  std::vector<Polynomial> basis;
  double top = 0.0;
  for (const auto& b : dc.b) {
    for (double c : b.coefficients()) top = std::max(top, std::abs(c));
  }
  bool spans = m > 0;
  for (const auto& b : dc.b) {
    std::vector<double> c(m, 0.0);
    for (int k = 0; k <= b.degree(); ++k) {
      if (k < m) {
        c[k] = b[k];
      } else if (std::abs(b[k]) > 1e-9 * top) {
        spans = false;
      }
    }
    basis.emplace_back(c);
  }
  if (spans) {
    double bound = 0.0, s_real = 0.0;
    bool real = false;
    for (const auto& z : multiplicityConditionRoots(dc.p0, 0.0, m)) {
      if (std::abs(z) > bound) {
        bound = std::abs(z);
        real = std::abs(z.imag()) <= 1e-9 * (1.0 + std::abs(z));
        s_real = z.real();
      }
    }
    const auto x = real ? placeMultipleRoot(dc.p0, 0.0, basis, s_real) : std::nullopt;
    if (x) {
      best.structured = true;
      best.bound = bound;
      for (int i = 0; i < m; ++i) gainRef(best.gains, st.gains[i]) = (*x)[i];
      best.radius = radiusAt(st, plant, best.gains, s);
      // The (m+1)-fold multiplier splits by ~eps^(1/(m+1)) in rounding.
      best.proven = std::abs(best.radius - bound) <= 1e-2 * std::max(bound, 1e-300);
      best.method = Method::MaximalMultiplicity;
      if (best.proven) return best;
    }
  }
  // Numerical search on the spectral radius, in gains scaled by their basis' size.
  std::vector<double> scales(m, 1.0);
  for (int i = 0; i < m; ++i) {
    double sz = 0.0;
    for (double c : dc.b[i].coefficients()) sz = std::max(sz, std::abs(c));
    double p = 0.0;
    for (double c : dc.p0.coefficients()) p = std::max(p, std::abs(c));
    scales[i] = sz > 0.0 ? p / sz : 1.0;
  }
  const auto toGains = [&](const std::vector<double>& x) {
    Gains g;
    for (int i = 0; i < m; ++i) gainRef(g, st.gains[i]) = scales[i] * x[i];
    return g;
  };
  std::vector<std::vector<double>> seeds{std::vector<double>(m, 0.0)};
  if (best.structured) {
    std::vector<double> x(m);
    for (int i = 0; i < m; ++i) x[i] = gainValue(best.gains, st.gains[i]) / scales[i];
    seeds.push_back(x);
  }
  const SearchResult r =
      multiStart([&](const std::vector<double>& x) { return radiusAt(st, plant, toGains(x), s); },
                 seeds, m, o);
  if (!best.structured || r.value < best.radius) {
    best.gains = toGains(r.x);
    best.radius = r.value;
    best.method = Method::NumericalSearch;
  }
  return best;
}

DigitalCritical criticalSamplingPeriod(const Plant& plant, Actuation a,
                                       const std::vector<std::string>& active, int d, double T_min,
                                       double T_max, const SearchOptions& o) {
  DigitalCritical out;
  const auto radius = [&](double T) {
    // A proven optimum is judged by its bound: the computed (m+1)-fold multiplier is split by
    // rounding (~eps^(1/(m+1))), which would move the crossing by as much.
    DigitalBest b = bestDigital(plant, a, active, Sampling{T, d}, o);
    if (b.proven) b.radius = b.bound;
    return b;
  };
  const int points = 30;
  double prev = T_min;
  DigitalBest prev_best = radius(T_min);
  if (!(prev_best.radius < 1.0)) {
    out.note = "no stable gain set found at the shortest period scanned";
    return out;
  }
  for (int i = 1; i < points; ++i) {
    const double T = T_min * std::pow(T_max / T_min, static_cast<double>(i) / (points - 1));
    const DigitalBest b = radius(T);
    if (!(b.radius < 1.0)) {
      double lo = prev, hi = T;
      for (int it = 0; it < 100 && hi - lo > 1e-12 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (radius(mid).radius < 1.0 ? lo : hi) = mid;
      }
      out.verdict = DelayVerdict::Critical;
      out.found = true;
      out.period_crit = 0.5 * (lo + hi);
      out.below = radius(out.period_crit * (1 - 1e-2));
      out.method = out.below.method;
      out.note = out.below.proven
                     ? "the Gauss-Lucas bound (proven) reaches 1 at the critical period"
                     : "numerical search: a lower bound on the critical period";
      return out;
    }
    prev = T;
    prev_best = b;
  }
  out.verdict = DelayVerdict::AlwaysStable;
  out.note = "stable gains at every scanned period up to " + std::to_string(T_max) + " s";
  return out;
}

}  // namespace balance::sim
