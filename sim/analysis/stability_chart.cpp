#include "sim/analysis/stability_chart.h"

#include <cmath>

#include "sim/analysis/continued_spectrum.h"
#include "sim/analysis/line_count.h"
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

using C = std::complex<double>;

// Seeds the next point of the row takes from a from-scratch spectrum: its rightmost roots
// in the upper half-plane (the from-scratch path lists every root of its resolved disk; the
// few rightmost are the ones a certificate needs).
constexpr int kSeeds = 4;

QuasiPolynomial cellFunction(const ChartSpec& s, const Characteristic& ch, double x, double y) {
  Gains g = s.fixed;
  gainRef(g, s.x.gain) = s.x.gain.scale * x;
  gainRef(g, s.y.gain) = s.y.gain.scale * y;
  return closedLoop(ch, g, s.delay);
}

// The from-scratch analysis of one point; returns the seeds for the next one (none if the
// spectrum is not certified or not retarded).
std::vector<C> analogueCell(const ChartSpec& s, const QuasiPolynomial& f, ChartCell& c) {
  SpectrumOptions o = s.spectrum;
  o.clusters = false;
  const Spectrum sp = rightmostRoots(f, o);
  c.type = sp.type;
  c.abscissa = sp.abscissa;
  c.unstable = sp.unstable;
  c.certified = sp.certified;
  c.on_boundary = sp.on_axis;
  c.rejected = sp.rejected;
  if (!sp.roots.empty()) c.rightmost = sp.roots.front().lambda;
  std::vector<C> seeds;
  if (!sp.certified || sp.type != DelayType::Retarded || sp.unstable < 0) return seeds;
  for (const auto& r : sp.roots) {
    if (r.lambda.imag() < 0.0) continue;
    seeds.push_back(r.lambda);
    if (static_cast<int>(seeds.size()) == kSeeds) break;
  }
  return seeds;
}

// The certificate's lines, sigma = -c / h (the delay sets the roots' scale), for charts whose
// corners are retarded quasi-polynomials (then every point shares their Q and h); none
// otherwise (every point from scratch).
std::vector<LineCounter> lineLevels(const ChartSpec& s, const Characteristic& ch) {
  std::vector<QuasiPolynomial> corners;
  for (double y : {s.y.lo, s.y.hi}) {
    for (double x : {s.x.lo, s.x.hi}) {
      corners.push_back(cellFunction(s, ch, x, y));
      const QuasiPolynomial& f = corners.back();
      // A corner without delayed terms (all gains zero there) still bounds the envelope.
      if (f.h == 0.0 || f.Q.degree() < 1 || f.R.degree() >= f.Q.degree()) return {};
    }
  }
  // d R / d x: R of the x gain alone at 1 (axis units); R is linear in the gains.
  ChartSpec unit = s;
  unit.fixed = Gains{};
  const Polynomial dR = cellFunction(unit, ch, 1.0, 0.0).R;
  std::vector<LineCounter> levels;
  for (double c : {0.01, 0.025, 0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.5}) {
    levels.emplace_back(corners, -c / corners.front().h, dR);
  }
  return levels;
}

void continuedCell(const ContinuedSpectrum& cs, ChartCell& c) {
  c.type = DelayType::Retarded;
  c.abscissa = cs.abscissa;
  c.unstable = cs.unstable;
  c.certified = true;
  c.on_boundary = false;
  c.rejected = 0;
  c.rightmost = cs.roots.front().lambda;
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
  if (s.shards < 1 || s.shard < 0 || s.shard >= s.shards)
    throw SpecError("chart shard " + std::to_string(s.shard) + " of " + std::to_string(s.shards));
  std::vector<int> rows;
  for (int j = s.shard; j < s.y.n; j += s.shards) rows.push_back(j);
  const std::vector<LineCounter> levels = !r.digital && s.method == ChartMethod::Continuation
                                              ? lineLevels(s, r.reduced)
                                              : std::vector<LineCounter>{};
  std::vector<int> continued(rows.size(), 0);
  parallelFor(static_cast<int>(rows.size()), s.threads, [&](int row) {
    const int j = rows[static_cast<std::size_t>(row)];
    std::vector<C> seeds;
    std::vector<LineAnchor> anchors;
    for (int i = 0; i < s.x.n; ++i) {
      auto& c = r.cells[static_cast<std::size_t>(j) * s.x.n + i];
      if (!r.digital) {
        const QuasiPolynomial f = cellFunction(s, r.reduced, c.x, c.y);
        if (!levels.empty() && !seeds.empty()) {
          if (const auto cs =
                  continueSpectrum(f, c.x, seeds, levels, anchors, s.spectrum.residual_tol)) {
            continuedCell(*cs, c);
            seeds.clear();
            for (const auto& root : cs->roots) seeds.push_back(root.lambda);
            ++continued[static_cast<std::size_t>(row)];
            continue;
          }
        }
        seeds = analogueCell(s, f, c);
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
  for (int n : continued) r.continued += n;
  return r;
}

}  // namespace balance::sim
