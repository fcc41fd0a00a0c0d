#pragma once
// The number of characteristic roots right of a vertical line Re lambda = sigma for the many
// quasi-polynomials of one stability chart: the argument principle of
// sim/analysis/argument_count.h (the same formula, the same sampling rules), with what the
// grid's points share computed once per line instead of once per point.
//
// Every point of a chart has the same Q and h (Q = P0 or P0 L does not depend on the gains,
// sim/analysis/quasi_polynomial.h); only R = sum gain_g B_g changes, and its coefficients are
// affine in the two axis gains. So |r_k| over the chart's rectangle is largest at a corner, and
// one radius Omega from the corners' coefficients bounds, for every point, where
// |R| <= rho |Q| on Re mu >= 0 (no root beyond it); the quarter circle's Q part and the roots
// of Q are shared too. Per point, only the walk along the line remains.
//
// Along a row only the x gain changes: R = R_x0 + (x - x0) dR, dR = dR/dx fixed. Rouche's
// theorem then carries a count to the row's next points without a walk: where
// |x - x0| |e^(-lambda h) dR(lambda)| < |Delta(lambda)| on the whole line, no root crosses it
// between x0 and x, so the count is the same. count() returns that reach: the smallest
// |Delta| / |e^(-lambda h) dR| over the walk's samples (the walk's steps keep |Delta|'s
// relative change per step small, so the caller keeps a margin of two on it).
//
// count() checks each point's own R against Omega (|R| <= rho |Q| there, as argument_count.h
// requires) and returns nullopt where argument_count.h would have had to say more than a
// number (a zero on the line, a count that is not an integer, a function that is not
// retarded or does not share Q and h): the caller then analyses the point from scratch.

#include <complex>
#include <optional>
#include <vector>

#include "sim/analysis/quasi_polynomial.h"

namespace balance::sim {

struct LineCount {
  int right = 0;       // roots with Re lambda > sigma
  double reach = 0.0;  // axis units of x: the count holds for |x - x0| below it (see above)
};

class LineCounter {
 public:
  // `corners`: the chart's corner functions (same Q and h > 0, deg R < deg Q; R may be zero at
  // a corner); sigma: the line; `dR`:
  // d R / d x along a row (x in axis units).
  LineCounter(const std::vector<QuasiPolynomial>& corners, double sigma, Polynomial dR);

  double sigma() const { return sigma_; }
  double omega() const { return omega_; }  // the half-disk's radius (1/s)
  // Roots of f with Re lambda > sigma; f must have the corners' Q and h and R within their
  // envelope (checked: nullopt otherwise).
  std::optional<LineCount> count(const QuasiPolynomial& f) const;

 private:
  double sigma_ = 0.0;
  double h_ = 0.0;
  Polynomial Q_;  // unshifted, to check that f shares it
  Polynomial dR_;
  double omega_ = 0.0;       // Omega
  double arc_q_ = 0.0;       // the quarter circle's change of arg from Q's roots
  double q_at_omega_ = 0.0;  // |q_n| Omega^n - sum_k<n |q_k| Omega^k of Q(sigma + mu)
  double rho_ = 0.5;
};

}  // namespace balance::sim
