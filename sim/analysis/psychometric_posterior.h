#pragma once
// 95 % credible intervals for a psychometric function (sim/analysis/psychometric.h) from its
// posterior on a grid, as psignifit 4 computes them (Schuett, Harmeling, Macke & Wichmann,
// Vision Res. 122 (2016) 105, sec. 2.3-2.5): the binomial likelihood times psignifit's default
// priors, evaluated on a grid over (threshold, width, lapse[, guess]) and marginalised by
// sums. No bootstrap and nothing random: the same data give the same intervals.
//
// The parameters: the 50 % threshold t of F (the x where F = 0.5) and the width w = |x(F =
// 0.95) - x(F = 0.05)|, in the parameter's unit, for both models (the logistic: alpha = t,
// beta = w / (2 ln 19); the Weibull: beta from w / t by bisection, then alpha), and the lapse
// and guess rates when fitted (psychometric.h's RateBounds; a fixed one is no dimension).
//
// The priors (psignifit 4's defaults, from its documentation; they assume the levels span the
// function), with xmin, xmax the extreme levels, r = xmax - xmin and s the smallest spacing of
// two levels:
//   threshold  1 on [xmin, xmax], raised-cosine flanks (1 + cos(2 pi d / r)) / 2 falling to 0
//              at half a range beyond (d the distance outside); > 0 for the Weibull
//   width      rise(w) fall(w): rise = (1 - cos(pi (w - s) / s)) / 2 from 0 at s to 1 at 2 s,
//              fall = (1 + cos(pi / 2 (w - r) / r)) / 2 from 1 at r to 0 at 3 r
//   lapse      Beta(1, 10), i.e. (1 - lapse)^9, truncated to the lapse bounds; guess the same
// Priors need not be normalised: the posterior is normalised on the grid.
//
// The grid (two stages, as psignifit): a coarse grid over the priors' whole support (the
// width log-spaced), then a fine one over the box holding all but 1e-5 of each marginal's
// coarse mass (one coarse cell wider each side), the midpoint rule in each cell. The point
// estimates are the marginal posterior medians (median of the threshold's marginal, of the
// 75 % threshold's distribution, ...); the grid's maximum is given too (`map_*`). The 95 %
// interval of a quantity is its marginal's 2.5 and 97.5 % quantiles, the mass of each cell
// spread evenly over it (so a quantile is interpolated within its cell).
//
// Pure computation: no clock, no I/O.

#include <vector>

#include "sim/analysis/psychometric.h"
#include "sim/analysis/psychometric_bootstrap.h"

namespace balance::sim {

// Points per dimension of each stage's grid.
struct PsychometricGrid {
  int threshold = 40, width = 40, rate = 12;  // coarse
  int fine_threshold = 60, fine_width = 50, fine_rate = 16;
};

struct PsychometricPosterior {
  // Marginal posterior medians and 95 % credible intervals.
  double threshold50 = 0.0, threshold75 = 0.0, width = 0.0, lapse = 0.0, guess = 0.0;
  PsychometricInterval threshold50_ci, threshold75_ci, width_ci, lapse_ci, guess_ci;
  // The fine grid's most probable cell.
  PsychometricShape map_shape;
  double map_guess = 0.0, map_lapse = 0.0;
  double map_threshold50 = 0.0, map_threshold75 = 0.0;
  int cells = 0;  // fine-grid cells evaluated
};

// The priors (unnormalised densities), exposed for tests. xmin < xmax, 0 < spacing <= xmax -
// xmin.
double thresholdPrior(double t, double xmin, double xmax);
double widthPrior(double w, double spacing, double range);
double ratePrior(double rate);  // Beta(1, 10) up to its constant: (1 - rate)^9

// The shape with F(t) = 0.5 and |x(0.95) - x(0.05)| = w. For the Weibull t > 0; its beta is
// clamped to psychometric.h's [0.5, 50] (so the width is not met outside it): `ok` false then.
PsychometricShape shapeOfThresholdWidth(PsychometricModel m, bool decreasing, double t, double w,
                                        bool* ok = nullptr);

// Throws SpecError as fitPsychometric does for data that cannot be fitted.
PsychometricPosterior posteriorPsychometric(const std::vector<StimulusLevel>& data,
                                            const PsychometricOptions& o,
                                            const PsychometricGrid& g = {});

}  // namespace balance::sim
