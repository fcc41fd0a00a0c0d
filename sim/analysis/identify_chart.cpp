#include "sim/analysis/identify_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <thread>

#include "sim/analysis/argument_count.h"
#include "sim/analysis/critical_delay.h"
#include "sim/analysis/sampled_map.h"
#include "sim/analysis/spectrum.h"
#include "sim/analysis/state_space.h"
#include "sim/parallel.h"
#include "sim/spec_error.h"

namespace balance::sim {

namespace {

// A sampling period longer than this many physics steps is digital control.
constexpr double kDigitalSteps = 1.5;
// The margin search: a geometric scan of the relative change up to kLinearFrom, then a
// linear one in kLinearStep steps up to 100 %, then bisection of the first loss to kRelTol.
constexpr double kGeometricFrom = 1e-4, kLinearFrom = 0.025, kLinearStep = 0.025;
constexpr double kRelTol = 1e-7;

int threadCount(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 2 : static_cast<int>(std::min(hw, 2u));
}

// The argument principle alone: no root right of the axis, none on it. The cheap test of the
// margins' and replicates' many loops (the fitted point itself gets loopStability).
bool stableByCount(const QuasiPolynomial& f) {
  if (f.type() == DelayType::Advanced) return false;
  const ArgumentCount n = countRootsRightOf(f, 0.0);
  return n.valid && !n.on_line && n.right == 0;
}

std::vector<double> values(const IdentifyResult& r) {
  std::vector<double> v;
  for (const auto& g : r.gains) v.push_back(g.value);
  return v;
}

// The first relative change t in (0, 1] (value -> value (1 + sign t)) at which `stable`
// fails, or NaN when it holds all the way.
double firstLoss(const std::function<bool(double)>& stable_at) {
  double last_ok = 0.0, t = kGeometricFrom;
  while (t <= 1.0 + 1e-12) {
    if (!stable_at(t)) {
      double lo = last_ok, hi = t;
      while (hi - lo > kRelTol * std::max(hi, 1e-3)) {
        const double mid = 0.5 * (lo + hi);
        (stable_at(mid) ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
    last_ok = t;
    t = t < kLinearFrom ? std::min(2.0 * t, kLinearFrom) : t + kLinearStep;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

std::string_view loopVerdictName(LoopVerdict v) {
  switch (v) {
    case LoopVerdict::Stable:
      return "stable";
    case LoopVerdict::Unstable:
      return "unstable";
    case LoopVerdict::Marginal:
      return "marginal";
    case LoopVerdict::Undetermined:
      return "undetermined";
  }
  return "?";
}

IdentifiedLoop IdentifiedLoop::of(const TrialSamples& trial, const IdentifyResult& r) {
  if (!trial.plant) throw SpecError("placing a fit on the chart needs the trial's plant");
  if (r.gains.empty()) throw SpecError("the trial was not identified: no gains to place");
  const double period = trial.spec.actuator.sampling_period;
  const bool digital = period > kDigitalSteps * trial.spec.dt;
  if (digital && r.model.form != ControllerForm::PD) {
    throw SpecError("digital control (sampling period " + std::to_string(period) +
                    " s) is placed for the pd model only, not " + formatControllerModel(r.model));
  }
  IdentifiedLoop loop;
  loop.plant = trial.plant;
  loop.actuation = trial.spec.actuation;
  loop.model = r.model;
  loop.terms = r.gains;
  loop.dead_time = trial.spec.visual_delay + trial.spec.actuator.motor_delay;
  loop.period = digital ? period : 0.0;
  std::vector<std::string> active;
  for (const GainEstimate& g : r.gains) {
    if (g.order > 1) continue;  // pda's acceleration gains: built on their P term below
    active.push_back(primaryGainName(*trial.plant, loop.actuation,
                                     GainAxis{g.name, g.coordinate, g.order, g.scale}));
  }
  loop.reduced = characteristic(*trial.plant, loop.actuation).reduced(active);
  for (const GainEstimate& g : r.gains) {
    if (g.order != 2) continue;
    const bool has_p = std::any_of(
        loop.reduced.terms.begin(), loop.reduced.terms.end(),
        [&](const CharacteristicTerm& t) { return t.coordinate == g.coordinate && t.order == 0; });
    if (!has_p) {
      throw SpecError("acceleration gain " + g.name +
                      " without the position gain of its coordinate");
    }
  }
  return loop;
}

namespace {

Gains physicalGains(const std::vector<GainEstimate>& terms, const std::vector<double>& gains) {
  Gains g;
  for (std::size_t j = 0; j < terms.size(); ++j) {
    const GainEstimate& t = terms[j];
    if (t.order == 0) g.P[t.coordinate] = t.scale * gains[j];
    if (t.order == 1) g.D[t.coordinate] = t.scale * gains[j];
  }
  return g;
}

}  // namespace

int IdentifiedLoop::delayPeriods(double tau_s) const {
  return std::max(0, static_cast<int>(std::lround((tau_s + dead_time) / period)));
}

QuasiPolynomial IdentifiedLoop::at(double tau_s, const std::vector<double>& gains,
                                   double lag) const {
  if (digital()) throw SpecError("a digital loop has no quasi-polynomial: use its sampled map");
  const Gains g = physicalGains(terms, gains);
  const DelayKernel kernel = model.form == ControllerForm::Gamma
                                 ? DelayKernel{DelayKernel::Kind::Gamma, model.gamma_n}
                                 : DelayKernel{};
  QuasiPolynomial f = closedLoop(reduced, g, LoopDelay{kernel, tau_s, dead_time});
  for (std::size_t j = 0; j < terms.size(); ++j) {
    const GainEstimate& t = terms[j];
    if (t.order != 2) continue;
    for (const CharacteristicTerm& c : reduced.terms) {
      // A_i q_i'' enters as A_i lambda^2 times the position term's polynomial.
      if (c.coordinate == t.coordinate && c.order == 0)
        f.R = f.R + c.B * Polynomial{0.0, 0.0, t.scale * gains[j]};
    }
  }
  if (model.form == ControllerForm::PDLag && lag > 0.0) f.Q = f.Q * Polynomial{1.0, lag};
  return f;
}

LoopStability loopStability(const QuasiPolynomial& f) {
  LoopStability s;
  const DelayType type = f.type();
  if (type == DelayType::Advanced) {
    s.verdict = LoopVerdict::Unstable;  // infinitely many roots with large real part
    s.unstable = -1;
    return s;
  }
  const Spectrum sp = rightmostRoots(f);
  if (!sp.roots.empty()) s.rightmost = sp.roots[0].lambda;
  s.abscissa = sp.abscissa;
  s.unstable = sp.unstable;
  if (type == DelayType::Neutral && sp.essential >= 0.0) {
    s.verdict = LoopVerdict::Unstable;
    return s;
  }
  const ArgumentCount ac = countRootsRightOf(f, 0.0);
  double unrefined_re = -std::numeric_limits<double>::infinity();
  for (const auto& u : sp.unrefined) unrefined_re = std::max(unrefined_re, u.lambda.real());
  const bool agree = ac.valid && !ac.on_line && ac.right == sp.unstable && sp.rejected == 0;
  s.verdict = !agree                               ? LoopVerdict::Undetermined
              : sp.unstable > 0                    ? LoopVerdict::Unstable
              : sp.on_axis || !(sp.abscissa < 0.0) ? LoopVerdict::Marginal
              : unrefined_re >= 0.0                ? LoopVerdict::Undetermined
                                                   : LoopVerdict::Stable;
  return s;
}

LoopStability loopStability(const IdentifiedLoop& loop, double tau_s,
                            const std::vector<double>& gains, double lag) {
  if (!loop.digital()) return loopStability(loop.at(tau_s, gains, lag));
  StateSpace ss = stateSpace(*loop.plant, loop.actuation);
  Eigen::RowVectorXd K = feedbackRow(ss, *loop.plant, physicalGains(loop.terms, gains));
  dropUnobserved(ss, K);  // drifting components: multiplier 1, read by nothing
  const SampledMap map = sampledMap(ss, K, loop.period, loop.delayPeriods(tau_s));
  const Multipliers mu = multipliers(map.G);
  LoopStability s;
  if (!mu.z.empty()) s.rightmost = mu.z[0];
  s.abscissa = std::log(mu.radius) / loop.period;
  for (const auto& z : mu.z) s.unstable += std::abs(z) > 1.0;
  s.verdict = !std::isfinite(mu.radius)          ? LoopVerdict::Undetermined
              : std::abs(mu.radius - 1.0) < 1e-9 ? LoopVerdict::Marginal
              : mu.radius < 1.0                  ? LoopVerdict::Stable
                                                 : LoopVerdict::Unstable;
  return s;
}

ChartPlacement placeOnChart(const TrialSamples& trial, const IdentifyResult& r,
                            const PlacementOptions& o) {
  ChartPlacement p;
  if (r.quality != IdentifyQuality::Ok) {
    p.note = "not identified (" + std::string(qualityName(r.quality)) + "): nothing to place";
    return p;
  }
  IdentifiedLoop loop;
  try {
    loop = IdentifiedLoop::of(trial, r);
  } catch (const SpecError& e) {
    p.note = e.what();
    return p;
  }
  p.placed = true;
  p.digital = loop.digital();
  p.tau_total = r.tau_s + loop.dead_time;
  const std::vector<double> v = values(r);
  p.point = loopStability(loop, r.tau_s, v, r.lag);
  // The many loops of the margins and replicates: the argument principle alone (analogue), or
  // the spectral radius (digital).
  const auto stable = [&](double tau, const std::vector<double>& g, double lag) {
    return loop.digital() ? loopStability(loop, tau, g, lag).verdict == LoopVerdict::Stable
                          : stableByCount(loop.at(tau, g, lag));
  };
  if (loop.digital()) {
    const double periods = p.tau_total / loop.period;
    p.note = "digital control: the total delay " + std::to_string(p.tau_total) + " s taken as " +
             std::to_string(loop.delayPeriods(r.tau_s)) + " sampling periods of " +
             std::to_string(loop.period) + " s (" + std::to_string(periods) +
             " exactly); rightmost root: the largest multiplier";
  }

  if (o.margins && p.point.verdict == LoopVerdict::Stable) {
    for (std::size_t j = 0; j < v.size(); ++j) {
      GainMargin m;
      m.gain = r.gains[j].name;
      m.value = v[j];
      const auto along = [&](double sign) {
        return [&, sign](double t) {
          std::vector<double> w = v;
          w[j] = v[j] * (1.0 + sign * t);
          return stable(r.tau_s, w, r.lag);
        };
      };
      if (v[j] != 0.0) {
        m.rel_up = firstLoss(along(1.0));
        m.rel_down = -firstLoss(along(-1.0));
        m.boundary_up = v[j] * (1.0 + m.rel_up);
        m.boundary_down = v[j] * (1.0 + m.rel_down);
      }
      p.margins.push_back(m);
    }
  }

  if (!r.draws.empty()) {
    std::vector<char> ok(r.draws.size(), 0);
    parallelFor(static_cast<int>(r.draws.size()), threadCount(o.threads), [&](int i) {
      const IdentifyResult::Draw& d = r.draws[static_cast<std::size_t>(i)];
      ok[static_cast<std::size_t>(i)] = stable(d.tau_s, d.gains, d.lag);
    });
    p.replicates = static_cast<int>(r.draws.size());
    p.stable_fraction = static_cast<double>(std::count(ok.begin(), ok.end(), 1)) /
                        static_cast<double>(p.replicates);
  }

  if (o.critical_delay && !loop.digital()) {
    CriticalDelaySpec c;
    const bool gamma = r.model.form == ControllerForm::Gamma;
    c.kernel = gamma ? DelayKernel{DelayKernel::Kind::Gamma, r.model.gamma_n} : DelayKernel{};
    c.dead_time = gamma ? loop.dead_time : 0.0;  // discrete: tau_crit of the total delay
    c.tau_max = o.critical_tau_max;
    c.search.threads = threadCount(o.threads);
    CriticalDelay cd;
    if (o.critical_cache != nullptr) {
      const std::string key = criticalDelayKey(loop.reduced, c);
      const auto it = o.critical_cache->find(key);
      cd = it != o.critical_cache->end()
               ? it->second
               : o.critical_cache->emplace(key, criticalDelay(loop.reduced, c)).first->second;
    } else {
      cd = criticalDelay(loop.reduced, c);
    }
    p.tau_crit_verdict = verdictName(cd.verdict);
    if (cd.verdict == DelayVerdict::Critical) {
      p.tau_crit = cd.tau_crit;
      p.delay_ratio = (gamma ? r.tau_s : p.tau_total) / cd.tau_crit;
    }
    if (r.model.form == ControllerForm::PDA || r.model.form == ControllerForm::PDLag) {
      p.note = "tau_crit is the plant's for a delayed PD law (without the " +
               formatControllerModel(r.model) + " model's extra term)";
    }
  }
  return p;
}

std::string criticalDelayKey(const Characteristic& reduced, const CriticalDelaySpec& s) {
  std::string k;
  char b[40];
  const auto put = [&](double v) {
    std::snprintf(b, sizeof b, "%a,", v);  // hexadecimal: exact
    k += b;
  };
  const auto poly = [&](const Polynomial& p) {
    for (double c : p.coefficients()) put(c);
    k += ';';
  };
  poly(reduced.P0);
  for (const CharacteristicTerm& t : reduced.terms) {
    k += t.gain + ':';
    poly(t.B);
  }
  k += formatKernel(s.kernel) + ';';
  put(s.dead_time);
  put(s.tau_min);
  put(s.tau_max);
  k += std::to_string(s.scan_points);
  return k;
}

ChartResult identifiedChart(const IdentifiedLoop& loop, const IdentifyResult& r, int x_gain,
                            int y_gain, double x_lo, double x_hi, double y_lo, double y_hi,
                            int points, int threads, const std::function<void()>& checkpoint) {
  const int n = static_cast<int>(r.gains.size());
  if (x_gain < 0 || x_gain >= n || y_gain < 0 || y_gain >= n || x_gain == y_gain) {
    throw SpecError("the chart needs two different estimated gains as its axes");
  }
  if (points < 2) throw SpecError("the chart needs at least 2 points per axis");
  ChartResult c;
  c.digital = loop.digital();
  c.reduced = loop.reduced;
  c.removed_zero_roots = loop.reduced.removed_zero_roots;
  c.x_n = c.y_n = points;
  c.cells.resize(static_cast<std::size_t>(points) * static_cast<std::size_t>(points));
  const std::vector<double> v = values(r);
  parallelFor(points, threadCount(threads), [&](int j) {
    if (checkpoint) checkpoint();
    for (int i = 0; i < points; ++i) {
      std::vector<double> w = v;
      w[static_cast<std::size_t>(x_gain)] = x_lo + (x_hi - x_lo) * i / (points - 1);
      w[static_cast<std::size_t>(y_gain)] = y_lo + (y_hi - y_lo) * j / (points - 1);
      const LoopStability s = loopStability(loop, r.tau_s, w, r.lag);
      ChartCell& cell = c.cells[static_cast<std::size_t>(j) * points + i];
      cell.x = w[static_cast<std::size_t>(x_gain)];
      cell.y = w[static_cast<std::size_t>(y_gain)];
      cell.abscissa = s.abscissa;
      cell.unstable = s.unstable;
      cell.rightmost = s.rightmost;
      cell.type = loop.digital() ? DelayType::Retarded : loop.at(r.tau_s, w, r.lag).type();
      cell.radius = loop.digital() ? std::abs(s.rightmost) : 0.0;
      cell.certified = s.verdict != LoopVerdict::Undetermined;
      cell.on_boundary = s.verdict == LoopVerdict::Marginal;
    }
  });
  return c;
}

}  // namespace balance::sim
