#pragma once
// The rightmost roots at a chart's grid point continued from its neighbour's, with a
// certificate instead of a new spectral discretization (sim/analysis/spectrum.h).
//
// Neighbouring points differ by a hair, so Newton's iteration (refineRoot) from the
// neighbour's roots lands on the roots here in a few steps. What it cannot tell is whether a
// root came in from elsewhere; the certificate is the argument principle
// (sim/analysis/line_count.h): on a line Re lambda = sigma left of both the rightmost root
// found and the imaginary axis, the number of roots right of the line equals the number of
// distinct roots found there. Then every root right of sigma is known: the spectral abscissa
// and the number of unstable roots are certified, as the from-scratch path certifies them.
//
// The line is one of a few fixed levels (the chart's LineCounters, shared by all points), the
// highest one below min(0, abscissa) that keeps clear of the roots found. Anything doubtful
// returns nullopt and the point is analysed from scratch: a root within 2e-9 (1 + |lambda|) of
// the axis (the from-scratch path's on-axis tolerance is 1e-9), a count that differs from the
// roots found (a seed lost, two seeds on one root, two roots closer than 1e-7 taken for one) or
// cannot be made, no level below the roots.

#include <complex>
#include <optional>
#include <vector>

#include "sim/analysis/line_count.h"
#include "sim/analysis/spectrum.h"

namespace balance::sim {

// A line's count at a point of the row and how far along the row it holds (line_count.h).
struct LineAnchor {
  double x = 0.0;
  double reach = -1.0;  // < 0: no count yet
  int right = 0;
};

struct ContinuedSpectrum {
  std::vector<CharacteristicRoot> roots;  // upper half-plane members, rightmost first
  double abscissa = 0.0;                  // 1/s
  int unstable = 0;                       // with multiplicity (a complex root counts twice)
  double line = 0.0;                      // the certifying line's sigma (1/s)
  bool walked = false;  // the count was made here (not carried by Rouche from an anchor)
};

// `levels`: LineCounters sorted by decreasing sigma. `seeds`: the neighbour's roots (Im >= 0).
// `x`: the point's x (axis units); `anchors` (one per level, kept along the row): where each
// line was last counted. A count is carried from its anchor while |x - anchor| is below half
// the reach (a margin of two on the sampled minimum); otherwise the line is walked here and
// the anchor moves.
std::optional<ContinuedSpectrum> continueSpectrum(const QuasiPolynomial& f, double x,
                                                  const std::vector<std::complex<double>>& seeds,
                                                  const std::vector<LineCounter>& levels,
                                                  std::vector<LineAnchor>& anchors,
                                                  double residual_tol = 1e-9);

}  // namespace balance::sim
