#pragma once
// Psychometric functions: the probability of success against an imposed parameter x (a
// visual delay, a stick length), fitted by maximum likelihood to binomial data, as psignifit
// 4 (Schuett et al., Vision Res. 122 (2016) 105) and Palamedes (Prins & Kingdom, Front.
// Psychol. 9 (2018) 1250) do:
//   P(x) = guess + (1 - guess - lapse) F(x; alpha, beta)
// with F one of
//   logistic  F(x) = 1 / (1 + exp(-(x - alpha) / beta))      alpha = x at F = 0.5, beta > 0 s
//   weibull   F(x) = 1 - exp(-(x / alpha)^beta)  (x >= 0)    alpha = x at F = 1 - 1/e, beta > 0
// For a task that gets HARDER as x grows (success falls with the delay), F is replaced by
// 1 - F: the same shape, decreasing. Then `lapse` is the failure rate at the easiest levels
// and `guess` the success rate at impossible levels (0 for balancing: nobody balances by
// chance, so it is fixed at 0 by default).
//
// Thresholds are of F, not of P: threshold(p) is the x where F = p (psignifit's convention),
// i.e. where P = guess + (1 - guess - lapse) p. With guess = lapse = 0 the two agree. For a
// decreasing task threshold(0.75) lies on the easy side of threshold(0.5). The width is
// |threshold(0.95) - threshold(0.05)| (psignifit's width with alpha = 0.05): the spread the
// benchmark measures bias against.
//
// The likelihood is binomial over levels: sum_i k_i ln P(x_i) + (n_i - k_i) ln(1 - P(x_i)).
// Guess and lapse are fixed (lo == hi) or fitted within bounds (lapse in [0, 0.1] by default,
// as psignifit's default prior). alpha and beta are bounded too, as psignifit's default priors
// bound them: the threshold within half the levels' range beyond them, the width from the
// smallest spacing of the levels to three ranges. So data a step function separates
// perfectly (every trial below a level succeeds, every one above fails) end at the steepest
// width the levels resolve instead of running off to beta = 0: `at_bound` says so. The search
// is a grid over (alpha, beta), then Nelder-Mead (sim/analysis/gain_search.h) in unbounded
// coordinates (a logistic map onto each bound interval), restarted once from its end.
//
// The goodness of fit is the deviance against the saturated model (every level its own
// success rate): 2 sum_i [k_i ln(k_i / (n_i P_i)) + (n_i - k_i) ln((n_i - k_i) / (n_i (1 -
// P_i)))]; its p-value comes from the parametric bootstrap (psychometric_bootstrap.h), since
// with few trials per level the chi-square law does not hold (Wichmann & Hill, Percept.
// Psychophys. 63 (2001) 1293).
//
// Pure computation: no clock, no I/O.

#include <string>
#include <string_view>
#include <vector>

namespace balance::sim {

enum class PsychometricModel { Logistic, Weibull };

// "logistic" / "weibull"; parse throws SpecError naming the accepted words.
std::string_view psychometricModelName(PsychometricModel m);
PsychometricModel parsePsychometricModel(std::string_view text);

// The Weibull's shape beta: 0.5 (shallower than an exponential) to 50 (a step); its width is
// bounded as the logistic's (the fit refuses a shape outside, the posterior gives it no mass).
inline constexpr double kWeibullBetaLo = 0.5, kWeibullBetaHi = 50.0;

// One stimulus level: k successes in n trials at x.
struct StimulusLevel {
  double x = 0.0;  // the parameter's unit
  int n = 0;       // trials (>= 1)
  int k = 0;       // successes (0 .. n)
};

// Trials one by one -> levels (equal x pooled, equal to 1e-9 of the largest |x|, so that
// rounding in a staircase's sums of steps does not split a level; sorted by x).
struct BinaryTrial {
  double x = 0.0;
  bool success = false;
};
std::vector<StimulusLevel> poolLevels(const std::vector<BinaryTrial>& trials);

// The shape: model, direction and its two parameters.
struct PsychometricShape {
  PsychometricModel model = PsychometricModel::Logistic;
  bool decreasing = false;  // success falls as x grows
  double alpha = 0.0;       // the parameter's unit
  double beta = 1.0;        // logistic: the parameter's unit; weibull: dimensionless shape
};

// F(x) in [0, 1], and its inverse: the x where F = p, p in (0, 1).
double psychometricF(const PsychometricShape& s, double x);
double thresholdOf(const PsychometricShape& s, double p);
// |thresholdOf(0.95) - thresholdOf(0.05)|.
double widthOf(const PsychometricShape& s);

// A parameter fixed (lo == hi) or fitted within [lo, hi].
struct RateBounds {
  double lo = 0.0;
  double hi = 0.0;
  bool fixed() const { return lo == hi; }
};

struct PsychometricOptions {
  PsychometricModel model = PsychometricModel::Logistic;
  bool decreasing = false;
  RateBounds guess{0.0, 0.0};  // success rate where F = 0, in [0, 0.5]
  RateBounds lapse{0.0, 0.1};  // 1 - success rate where F = 1, in [0, 0.5]
};

struct PsychometricFit {
  PsychometricShape shape;
  double guess = 0.0, lapse = 0.0;
  double threshold50 = 0.0;  // x where F = 0.5
  double threshold75 = 0.0;  // x where F = 0.75
  double width = 0.0;        // widthOf(shape)
  double log_likelihood = 0.0;
  double deviance = 0.0;
  int levels = 0, trials = 0;
  bool at_bound = false;   // a fitted parameter ended at (within 0.1 % of) its bound
  std::string bound_note;  // which one, e.g. "beta at its steepest bound"
  int evaluations = 0;
};

// P(x) of a fit.
double successProbability(const PsychometricShape& s, double guess, double lapse, double x);

// Binomial log-likelihood (without the binomial coefficients) and deviance of a function on
// data.
double logLikelihood(const std::vector<StimulusLevel>& data, const PsychometricShape& s,
                     double guess, double lapse);
double devianceOf(const std::vector<StimulusLevel>& data, const PsychometricShape& s, double guess,
                  double lapse);

// The levels' extent: the extreme levels, the smallest spacing of two levels, the trials.
// Throws SpecError as fitPsychometric does.
struct LevelSpan {
  double xmin = 0.0, xmax = 0.0, spacing = 0.0;
  int trials = 0;
};
LevelSpan checkLevels(const std::vector<StimulusLevel>& data, const PsychometricOptions& o);

// Throws SpecError for data that cannot be fitted (fewer than two distinct levels, a level
// with n < 1 or k outside 0..n, a negative x for the Weibull, bad bounds), naming the problem.
PsychometricFit fitPsychometric(const std::vector<StimulusLevel>& data,
                                const PsychometricOptions& o);

}  // namespace balance::sim
