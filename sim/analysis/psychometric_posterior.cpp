#include "sim/analysis/psychometric_posterior.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "sim/spec_error.h"

namespace balance::sim {

namespace {

// As in the likelihood of psychometric.cpp: P is kept this far from 0 and 1 in the logarithms.
constexpr double kProbabilityFloor = 1e-12;
// The fine grid covers all but this much of each coarse marginal's mass (split between the
// two tails), plus one coarse cell each side.
constexpr double kFineTail = 1e-5;
// The Weibull's threshold grid starts this fraction of its upper end above 0 (x > 0).
constexpr double kWeibullThresholdFloor = 1e-3;
// Bisection steps for the Weibull's beta (log-spaced bracket of 100: 2^-60 of it).
constexpr int kBisections = 60;

constexpr double kPi = std::numbers::pi;

// One dimension of a grid: n cells over [lo, hi], linear or log-spaced, each cell's centre
// and its width (the midpoint rule's weight).
struct Axis {
  double lo = 0.0, hi = 0.0;
  int n = 1;
  bool log = false;
  bool fixed() const { return lo == hi; }
  int cells() const { return fixed() ? 1 : n; }
  // Cell edge i (0..n).
  double edge(int i) const {
    if (fixed()) return lo;
    const double u = static_cast<double>(i) / n;
    return log ? lo * std::pow(hi / lo, u) : lo + (hi - lo) * u;
  }
  double centre(int i) const {
    if (fixed()) return lo;
    const double u = (i + 0.5) / n;
    return log ? lo * std::pow(hi / lo, u) : lo + (hi - lo) * u;
  }
  double volume(int i) const { return fixed() ? 1.0 : edge(i + 1) - edge(i); }
};

// The cells a grid's marginal mass (normalised) says matter: [edge(first - 1), edge(last +
// 2)] where first and last bound all but kFineTail of it.
Axis narrowed(const Axis& a, const std::vector<double>& mass, int fine_n) {
  if (a.fixed()) return a;
  double cum = 0.0;
  int first = 0, last = a.n - 1;
  for (int i = 0; i < a.n; ++i) {
    if (cum + mass[static_cast<std::size_t>(i)] > 0.5 * kFineTail) {
      first = i;
      break;
    }
    cum += mass[static_cast<std::size_t>(i)];
  }
  cum = 0.0;
  for (int i = a.n - 1; i >= 0; --i) {
    if (cum + mass[static_cast<std::size_t>(i)] > 0.5 * kFineTail) {
      last = i;
      break;
    }
    cum += mass[static_cast<std::size_t>(i)];
  }
  Axis f = a;
  f.lo = a.edge(std::max(0, first - 1));
  f.hi = a.edge(std::min(a.n, last + 2));
  f.n = fine_n;
  return f;
}

// The q-quantile of a discrete distribution (values with masses summing to 1; equal values
// are one atom): each atom's cumulative mass taken at its middle, linear between atoms.
double massQuantile(std::vector<std::pair<double, double>> atoms, double q) {
  std::sort(atoms.begin(), atoms.end());
  std::size_t n = 0;
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    if (n > 0 && atoms[i].first == atoms[n - 1].first)
      atoms[n - 1].second += atoms[i].second;
    else
      atoms[n++] = atoms[i];
  }
  atoms.resize(n);
  double cum = 0.0;
  double prev_mid = 0.0, prev_v = atoms.front().first;
  for (const auto& [v, m] : atoms) {
    const double mid = cum + 0.5 * m;
    if (mid >= q) {
      if (mid <= prev_mid) return v;
      return prev_v + (v - prev_v) * (q - prev_mid) / (mid - prev_mid);
    }
    cum += m;
    prev_mid = mid;
    prev_v = v;
  }
  return atoms.back().first;
}

PsychometricInterval interval95(const std::vector<std::pair<double, double>>& atoms) {
  return {massQuantile(atoms, 0.025), massQuantile(atoms, 0.975)};
}

// One grid: every cell's (t, w, guess, lapse) with its posterior mass (normalised), and the
// most probable cell.
struct GridCell {
  double t, w, guess, lapse, t75, mass;
  int it, iw, ig, il;  // the cell's index on each axis
};

struct Evaluated {
  std::vector<GridCell> cells;
  std::size_t best = 0;
  PsychometricShape best_shape;
};

// The Weibull's width over its 50 % threshold as a function of beta (decreasing):
// (c95^(1/b) - c05^(1/b)) / c50^(1/b), c_p = -ln(1 - p).
double weibullWidthRatio(double b) {
  const double c05 = -std::log1p(-0.05), c50 = std::log(2.0), c95 = std::log(20.0);
  return (std::pow(c95, 1.0 / b) - std::pow(c05, 1.0 / b)) / std::pow(c50, 1.0 / b);
}

Evaluated evaluate(const std::vector<StimulusLevel>& data, const PsychometricOptions& o,
                   const LevelSpan& span, const Axis& t_axis, const Axis& w_axis,
                   const Axis& g_axis, const Axis& l_axis) {
  Evaluated ev;
  const double range = span.xmax - span.xmin;
  std::vector<double> log_post;
  std::vector<double> f(data.size());
  double best = -std::numeric_limits<double>::infinity();
  for (int it = 0; it < t_axis.cells(); ++it) {
    const double t = t_axis.centre(it);
    const double pt = thresholdPrior(t, span.xmin, span.xmax);
    if (pt <= 0.0) continue;
    for (int iw = 0; iw < w_axis.cells(); ++iw) {
      const double w = w_axis.centre(iw);
      const double pw = widthPrior(w, span.spacing, range);
      if (pw <= 0.0) continue;
      bool ok = true;
      const PsychometricShape s = shapeOfThresholdWidth(o.model, o.decreasing, t, w, &ok);
      if (!ok) continue;
      for (std::size_t i = 0; i < data.size(); ++i) f[i] = psychometricF(s, data[i].x);
      const double t75 = thresholdOf(s, 0.75);
      const double base = std::log(pt * t_axis.volume(it)) + std::log(pw * w_axis.volume(iw));
      for (int ig = 0; ig < g_axis.cells(); ++ig) {
        const double g = g_axis.centre(ig);
        const double pg = g_axis.fixed() ? 1.0 : ratePrior(g) * g_axis.volume(ig);
        for (int il = 0; il < l_axis.cells(); ++il) {
          const double l = l_axis.centre(il);
          const double pl = l_axis.fixed() ? 1.0 : ratePrior(l) * l_axis.volume(il);
          double ll = base + std::log(pg) + std::log(pl);
          for (std::size_t i = 0; i < data.size(); ++i) {
            const double p =
                std::clamp(g + (1.0 - g - l) * f[i], kProbabilityFloor, 1.0 - kProbabilityFloor);
            ll += data[i].k * std::log(p) + (data[i].n - data[i].k) * std::log1p(-p);
          }
          if (ll > best) {
            best = ll;
            ev.best = ev.cells.size();
            ev.best_shape = s;
          }
          ev.cells.push_back({t, w, g, l, t75, 0.0, it, iw, ig, il});
          log_post.push_back(ll);
        }
      }
    }
  }
  if (ev.cells.empty()) throw SpecError("the psychometric posterior has no mass on its grid");
  double total = 0.0;
  for (std::size_t c = 0; c < ev.cells.size(); ++c) {
    ev.cells[c].mass = std::exp(log_post[c] - best);
    total += ev.cells[c].mass;
  }
  for (GridCell& c : ev.cells) c.mass /= total;
  return ev;
}

// The marginal mass of each cell of an axis.
std::vector<double> marginalOn(const Axis& a, const std::vector<GridCell>& cells,
                               int GridCell::*index) {
  std::vector<double> m(static_cast<std::size_t>(a.cells()), 0.0);
  for (const GridCell& c : cells) m[static_cast<std::size_t>(c.*index)] += c.mass;
  return m;
}

std::vector<std::pair<double, double>> atomsOf(const std::vector<GridCell>& cells,
                                               double GridCell::*member) {
  std::vector<std::pair<double, double>> atoms;
  atoms.reserve(cells.size());
  for (const GridCell& c : cells) atoms.emplace_back(c.*member, c.mass);
  return atoms;
}

}  // namespace

double thresholdPrior(double t, double xmin, double xmax) {
  const double r = xmax - xmin;
  if (t >= xmin && t <= xmax) return 1.0;
  const double d = t < xmin ? xmin - t : t - xmax;
  if (d > 0.5 * r) return 0.0;
  return 0.5 * (1.0 + std::cos(2.0 * kPi * d / r));
}

double widthPrior(double w, double spacing, double range) {
  double rise = 1.0, fall = 1.0;
  if (w < spacing) return 0.0;
  if (w < 2.0 * spacing) rise = 0.5 * (1.0 - std::cos(kPi * (w - spacing) / spacing));
  if (w > 3.0 * range) return 0.0;
  if (w > range) fall = 0.5 * (1.0 + std::cos(0.5 * kPi * (w - range) / range));
  return rise * fall;
}

double ratePrior(double rate) {
  return std::pow(1.0 - rate, 9.0);
}

PsychometricShape shapeOfThresholdWidth(PsychometricModel m, bool decreasing, double t, double w,
                                        bool* ok) {
  PsychometricShape s;
  s.model = m;
  s.decreasing = decreasing;
  if (ok) *ok = true;
  if (m == PsychometricModel::Logistic) {
    s.alpha = t;
    s.beta = w / (2.0 * std::log(19.0));
    return s;
  }
  // The Weibull: F(t) = 0.5 and the width w fix beta by w / t = weibullWidthRatio(beta).
  const double ratio = w / t;
  double lo = std::log(kWeibullBetaLo), hi = std::log(kWeibullBetaHi);
  if (ratio > weibullWidthRatio(kWeibullBetaLo) || ratio < weibullWidthRatio(kWeibullBetaHi)) {
    if (ok) *ok = false;
  }
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (weibullWidthRatio(std::exp(mid)) > ratio)
      lo = mid;
    else
      hi = mid;
  }
  s.beta = std::exp(0.5 * (lo + hi));
  s.alpha = t / std::pow(std::log(2.0), 1.0 / s.beta);
  return s;
}

PsychometricPosterior posteriorPsychometric(const std::vector<StimulusLevel>& data,
                                            const PsychometricOptions& o,
                                            const PsychometricGrid& g) {
  const LevelSpan span = checkLevels(data, o);
  const double range = span.xmax - span.xmin;
  Axis t{span.xmin - 0.5 * range, span.xmax + 0.5 * range, g.threshold, false};
  if (o.model == PsychometricModel::Weibull) t.lo = std::max(t.lo, kWeibullThresholdFloor * t.hi);
  const Axis w{span.spacing, 3.0 * range, g.width, true};
  const Axis ga{o.guess.lo, o.guess.hi, g.rate, false};
  const Axis la{o.lapse.lo, o.lapse.hi, g.rate, false};

  // The coarse grid, then the fine one over where the coarse mass is.
  const Evaluated coarse = evaluate(data, o, span, t, w, ga, la);
  const Axis ft = narrowed(t, marginalOn(t, coarse.cells, &GridCell::it), g.fine_threshold);
  const Axis fw = narrowed(w, marginalOn(w, coarse.cells, &GridCell::iw), g.fine_width);
  const Axis fg = narrowed(ga, marginalOn(ga, coarse.cells, &GridCell::ig), g.fine_rate);
  const Axis fl = narrowed(la, marginalOn(la, coarse.cells, &GridCell::il), g.fine_rate);
  const Evaluated fine = evaluate(data, o, span, ft, fw, fg, fl);

  PsychometricPosterior out;
  out.cells = static_cast<int>(fine.cells.size());
  const auto t50 = atomsOf(fine.cells, &GridCell::t), t75 = atomsOf(fine.cells, &GridCell::t75);
  const auto wd = atomsOf(fine.cells, &GridCell::w);
  const auto guesses = atomsOf(fine.cells, &GridCell::guess),
             lapses = atomsOf(fine.cells, &GridCell::lapse);
  out.threshold50 = massQuantile(t50, 0.5);
  out.threshold75 = massQuantile(t75, 0.5);
  out.width = massQuantile(wd, 0.5);
  out.guess = massQuantile(guesses, 0.5);
  out.lapse = massQuantile(lapses, 0.5);
  out.threshold50_ci = interval95(t50);
  out.threshold75_ci = interval95(t75);
  out.width_ci = interval95(wd);
  out.guess_ci = interval95(guesses);
  out.lapse_ci = interval95(lapses);
  const GridCell& best = fine.cells[fine.best];
  out.map_shape = fine.best_shape;
  out.map_guess = best.guess;
  out.map_lapse = best.lapse;
  out.map_threshold50 = best.t;
  out.map_threshold75 = best.t75;
  return out;
}

}  // namespace balance::sim
