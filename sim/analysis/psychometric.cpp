#include "sim/analysis/psychometric.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "sim/analysis/gain_search.h"
#include "sim/spec_error.h"

namespace balance::sim {

namespace {

// P is kept this far from 0 and 1 in the logarithms: a function with guess = 0 that is
// exactly 0 at a level with a success would otherwise have -inf likelihood, which the search
// cannot descend from.
constexpr double kProbabilityFloor = 1e-12;
// The bounds of the threshold and the width, from the levels (psignifit 4's default priors'
// support, Schuett et al. 2016 sec. 2.4): the threshold within half the range of x beyond the
// data, the width (5-95 %) from the smallest spacing of the levels (a function steeper than
// that is a step the levels cannot resolve: with a staircase's few trials an unbounded fit
// takes it, and its bootstrap, re-drawing from a step, then sees no variation at all) to
// three ranges.
constexpr double kAlphaBeyond = 0.5;
constexpr double kSteepestSpacings = 1.0;
constexpr double kShallowestRanges = 3.0;
// Grid of starts before Nelder-Mead.
constexpr int kGridAlpha = 15, kGridBeta = 9;
constexpr int kSearchEvaluations = 2000;
// A fitted value within this fraction of its bound interval from an end counts as at it.
constexpr double kAtBound = 1e-3;

// Stimulus values equal to this relative precision are one level (poolLevels).
constexpr double kSameLevel = 1e-9;

// ln(p / (1 - p)).
double logit(double p) {
  return std::log(p / (1.0 - p));
}

// Increasing F and its inverse.
double riseF(PsychometricModel m, double alpha, double beta, double x) {
  if (m == PsychometricModel::Logistic) return 1.0 / (1.0 + std::exp(-(x - alpha) / beta));
  if (x <= 0.0) return 0.0;
  return -std::expm1(-std::pow(x / alpha, beta));
}

double riseInverse(PsychometricModel m, double alpha, double beta, double p) {
  if (m == PsychometricModel::Logistic) return alpha + beta * logit(p);
  return alpha * std::pow(-std::log1p(-p), 1.0 / beta);
}

// 0 ln 0 = 0.
double xlogy(double x, double y) {
  return x == 0.0 ? 0.0 : x * std::log(y);
}

// A bounded value from an unbounded search coordinate and back.
struct Bounded {
  double lo, hi;
  double value(double z) const { return lo + (hi - lo) / (1.0 + std::exp(-z)); }
  double coordinate(double v) const {
    const double u = std::clamp((v - lo) / (hi - lo), 1e-6, 1.0 - 1e-6);
    return logit(u);
  }
  bool fixed() const { return lo == hi; }
  bool atEnd(double v) const {
    return v - lo <= kAtBound * (hi - lo) || hi - v <= kAtBound * (hi - lo);
  }
};

void checkRate(const RateBounds& b, const char* name) {
  if (!(b.lo >= 0.0 && b.hi <= 0.5 && b.lo <= b.hi)) {
    throw SpecError(std::string(name) + " bounds [" + std::to_string(b.lo) + ", " +
                    std::to_string(b.hi) + "] must satisfy 0 <= lo <= hi <= 0.5");
  }
}

}  // namespace

std::string_view psychometricModelName(PsychometricModel m) {
  return m == PsychometricModel::Logistic ? "logistic" : "weibull";
}

PsychometricModel parsePsychometricModel(std::string_view text) {
  if (text == "logistic") return PsychometricModel::Logistic;
  if (text == "weibull") return PsychometricModel::Weibull;
  throw SpecError("unknown psychometric model '" + std::string(text) +
                  "' (accepted: logistic, weibull)");
}

std::vector<StimulusLevel> poolLevels(const std::vector<BinaryTrial>& trials) {
  std::map<double, StimulusLevel> by_x;
  double scale = 0.0;
  for (const BinaryTrial& t : trials) scale = std::max(scale, std::abs(t.x));
  // Levels a staircase reached by different sums of steps (0.02 + 0.04 and 0.06) differ in
  // their last bits: equal within this, they are one level.
  const double tol = kSameLevel * scale;
  for (const BinaryTrial& t : trials) {
    auto it = by_x.lower_bound(t.x - tol);
    if (it == by_x.end() || it->first > t.x + tol)
      it = by_x.emplace(t.x, StimulusLevel{t.x, 0, 0}).first;
    ++it->second.n;
    it->second.k += t.success ? 1 : 0;
  }
  std::vector<StimulusLevel> out;
  out.reserve(by_x.size());
  for (const auto& [x, l] : by_x) out.push_back(l);
  return out;
}

double psychometricF(const PsychometricShape& s, double x) {
  const double f = riseF(s.model, s.alpha, s.beta, x);
  return s.decreasing ? 1.0 - f : f;
}

double thresholdOf(const PsychometricShape& s, double p) {
  return riseInverse(s.model, s.alpha, s.beta, s.decreasing ? 1.0 - p : p);
}

double widthOf(const PsychometricShape& s) {
  return std::abs(thresholdOf(s, 0.95) - thresholdOf(s, 0.05));
}

double successProbability(const PsychometricShape& s, double guess, double lapse, double x) {
  return guess + (1.0 - guess - lapse) * psychometricF(s, x);
}

double logLikelihood(const std::vector<StimulusLevel>& data, const PsychometricShape& s,
                     double guess, double lapse) {
  double ll = 0.0;
  for (const StimulusLevel& l : data) {
    const double p = std::clamp(successProbability(s, guess, lapse, l.x), kProbabilityFloor,
                                1.0 - kProbabilityFloor);
    ll += l.k * std::log(p) + (l.n - l.k) * std::log1p(-p);
  }
  return ll;
}

double devianceOf(const std::vector<StimulusLevel>& data, const PsychometricShape& s, double guess,
                  double lapse) {
  double d = 0.0;
  for (const StimulusLevel& l : data) {
    const double p = std::clamp(successProbability(s, guess, lapse, l.x), kProbabilityFloor,
                                1.0 - kProbabilityFloor);
    const double k = l.k, f = l.n - l.k, n = l.n;
    d += xlogy(k, k / (n * p)) + xlogy(f, f / (n * (1.0 - p)));
  }
  return 2.0 * d;
}

LevelSpan checkLevels(const std::vector<StimulusLevel>& data, const PsychometricOptions& o) {
  checkRate(o.guess, "guess");
  checkRate(o.lapse, "lapse");
  if (o.guess.hi + o.lapse.hi >= 1.0) throw SpecError("guess + lapse must stay below 1");
  LevelSpan span;
  span.xmin = std::numeric_limits<double>::infinity();
  span.xmax = -span.xmin;
  for (const StimulusLevel& l : data) {
    if (!std::isfinite(l.x)) throw SpecError("a stimulus level is not finite");
    if (l.n < 1 || l.k < 0 || l.k > l.n) {
      throw SpecError("level x = " + std::to_string(l.x) + ": " + std::to_string(l.k) +
                      " successes of " + std::to_string(l.n) + " trials");
    }
    if (o.model == PsychometricModel::Weibull && l.x < 0.0) {
      throw SpecError("the Weibull needs x >= 0 (level x = " + std::to_string(l.x) +
                      "): fit the logistic");
    }
    span.xmin = std::min(span.xmin, l.x);
    span.xmax = std::max(span.xmax, l.x);
    span.trials += l.n;
  }
  if (!(span.xmax > span.xmin)) {
    throw SpecError("the parameter never varied (" + std::to_string(data.size()) +
                    " level(s)): a psychometric function needs at least two levels");
  }
  std::vector<double> xs;
  for (const StimulusLevel& l : data) xs.push_back(l.x);
  std::sort(xs.begin(), xs.end());
  span.spacing = span.xmax - span.xmin;
  for (std::size_t i = 1; i < xs.size(); ++i) {
    if (xs[i] > xs[i - 1]) span.spacing = std::min(span.spacing, xs[i] - xs[i - 1]);
  }
  return span;
}

PsychometricFit fitPsychometric(const std::vector<StimulusLevel>& data,
                                const PsychometricOptions& o) {
  const LevelSpan span = checkLevels(data, o);
  const double xmin = span.xmin, xmax = span.xmax, spacing = span.spacing;
  const int trials = span.trials;
  const double range = xmax - xmin;
  const Bounded width{kSteepestSpacings * spacing, kShallowestRanges * range};
  // ln 19 * 2: the logistic's width per unit beta.
  const double logistic_width = 2.0 * std::log(19.0);
  Bounded alpha{}, beta{};
  if (o.model == PsychometricModel::Logistic) {
    alpha = {xmin - kAlphaBeyond * range, xmax + kAlphaBeyond * range};
    beta = {width.lo / logistic_width, width.hi / logistic_width};
  } else {
    alpha = {1e-3 * (xmax + kAlphaBeyond * range), xmax + kAlphaBeyond * range};
    beta = {kWeibullBetaLo, kWeibullBetaHi};
  }
  const Bounded guess{o.guess.lo, o.guess.hi}, lapse{o.lapse.lo, o.lapse.hi};

  // Search coordinates: alpha, beta, then guess and lapse when fitted.
  const auto unpack = [&](const std::vector<double>& z, double& g, double& l) {
    PsychometricShape s;
    s.model = o.model;
    s.decreasing = o.decreasing;
    s.alpha = alpha.value(z[0]);
    s.beta = beta.value(z[1]);
    std::size_t i = 2;
    g = guess.fixed() ? guess.lo : guess.value(z[i++]);
    l = lapse.fixed() ? lapse.lo : lapse.value(z[i++]);
    return s;
  };
  const Objective negLL = [&](const std::vector<double>& z) {
    double g = 0.0, l = 0.0;
    const PsychometricShape s = unpack(z, g, l);
    if (o.model == PsychometricModel::Weibull) {
      const double w = widthOf(s);
      if (!(w >= width.lo && w <= width.hi)) return std::numeric_limits<double>::infinity();
    }
    return -logLikelihood(data, s, g, l);
  };

  // The grid: alpha across the data, beta log-spaced over its bounds; guess and lapse at
  // the middle of their bounds (a 2-D grid is enough: they only scale the function).
  std::vector<double> start;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kGridAlpha; ++i) {
    const double a =
        o.model == PsychometricModel::Logistic
            ? xmin + range * i / (kGridAlpha - 1)
            : std::max(alpha.lo, xmin) + (xmax - std::max(alpha.lo, xmin)) * i / (kGridAlpha - 1);
    for (int j = 0; j < kGridBeta; ++j) {
      const double b = beta.lo * std::pow(beta.hi / beta.lo, (j + 0.5) / kGridBeta);
      std::vector<double> z{alpha.coordinate(a), beta.coordinate(b)};
      if (!guess.fixed()) z.push_back(0.0);
      if (!lapse.fixed()) z.push_back(0.0);
      const double v = negLL(z);
      if (v < best) {
        best = v;
        start = z;
      }
    }
  }
  SearchResult r = nelderMead(negLL, start, 0.5, kSearchEvaluations);
  const int first = r.evaluations;
  r = nelderMead(negLL, r.x, 0.1, kSearchEvaluations);  // a restart: NM can stall early

  PsychometricFit fit;
  fit.shape = unpack(r.x, fit.guess, fit.lapse);
  fit.threshold50 = thresholdOf(fit.shape, 0.5);
  fit.threshold75 = thresholdOf(fit.shape, 0.75);
  fit.width = widthOf(fit.shape);
  fit.log_likelihood = -r.value;
  fit.deviance = devianceOf(data, fit.shape, fit.guess, fit.lapse);
  fit.levels = static_cast<int>(data.size());
  fit.trials = trials;
  fit.evaluations = first + r.evaluations + kGridAlpha * kGridBeta;
  std::vector<std::string> notes;
  if (alpha.atEnd(fit.shape.alpha))
    notes.push_back("the threshold at its bound, half a range beyond the levels");
  // The width at a bound (the Weibull's reaches its bounds through the objective's refusal,
  // so within 1 %); the Weibull's beta at its own bounds.
  const double wtol = o.model == PsychometricModel::Logistic ? kAtBound : 1e-2;
  if (fit.width <= width.lo * (1 + wtol)) {
    notes.push_back(
        "the width at its steepest bound, the smallest spacing of the levels (the "
        "data are a step)");
  } else if (fit.width >= width.hi * (1 - wtol)) {
    notes.push_back("the width at its shallowest bound, three ranges of the levels");
  } else if (o.model == PsychometricModel::Weibull && beta.atEnd(fit.shape.beta)) {
    notes.push_back("beta at its bound");
  }
  fit.at_bound = !notes.empty();
  for (std::size_t i = 0; i < notes.size(); ++i) fit.bound_note += (i ? "; " : "") + notes[i];
  return fit;
}

}  // namespace balance::sim
