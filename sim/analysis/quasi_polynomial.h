#pragma once
// The closed loop's exact characteristic function with the delay kernel's rational part
// cleared: a quasi-polynomial with real coefficients and one discrete delay h >= 0,
//
//   Delta(lambda) = Q(lambda) + e^(-lambda h) R(lambda).
//
// From the characteristic function Delta = P0 + E c, c = sum_g gain_g B_g
// (sim/analysis/characteristic.h) and the loop's delays:
//   discrete kernel, E = e^(-lambda (tau + d)):          Q = P0,       R = c, h = tau + d;
//   gamma kernel (paper 001 eq. 2.3), E = e^(-lambda d) / L, L = (1 + lambda tau/n)^(n+1):
//                                        d > 0:          Q = P0 L,     R = c, h = d;
//                                        d = 0:          Q = P0 L + c, R = 0, h = 0,
// where d is the pure dead time in series with the reaction delay (visual delay plus motor
// delay). With h = 0 the loop is finite-dimensional and Delta a polynomial (the gamma kernel
// alone is a chain of n+1 lags: paper 001's "the otherwise infinite dimensional system
// becomes finite dimensional"). Multiplying by L adds no root: L vanishes only at -n/tau,
// a pole of Delta (generically c(-n/tau) != 0).
//
// Type (paper 000 sec. 1): retarded when deg R < deg Q, neutral when equal (the highest
// derivative also appears delayed), advanced when deg R > deg Q.

#include <complex>

#include "sim/analysis/characteristic.h"
#include "sim/analysis/polynomial.h"
#include "sim/delay_kernel.h"

namespace balance::sim {

// What the analysis needs to know about the loop's delays.
struct LoopDelay {
  DelayKernel kernel;      // the model subject's reaction delay: discrete or gamma:n
  double tau = 0.0;        // s, the kernel's tau (discrete delay, or the gamma weight's mode)
  double dead_time = 0.0;  // s, pure delay in series (visual delay + motor delay)

  // Total discrete delay (s) after clearing the gamma kernel's rational part.
  double discreteDelay() const;
  // The kernel's transform times e^(-lambda dead_time): E(lambda) of characteristic.h.
  std::complex<double> transform(std::complex<double> lambda) const;
};

struct QuasiPolynomial {
  Polynomial Q;
  Polynomial R;
  double h = 0.0;  // s

  // True when Delta is a polynomial (no delay left): its spectrum is finite.
  bool polynomial() const { return R.isZero() || h == 0.0; }
  DelayType type() const;
  // |r_n / q_n| for a neutral function: its roots chain towards Re lambda = ln(ratio) / h
  // (the essential spectrum of the difference operator); 0 otherwise.
  double neutralRatio() const;

  std::complex<double> operator()(std::complex<double> lambda) const;
  // Delta, Delta', Delta'' at lambda (d[0..2]).
  void derivatives(std::complex<double> lambda, std::complex<double> d[3]) const;
  // The size of Delta's terms at lambda: sum |q_k| |lambda|^k + |e^(-lambda h)| sum |r_k|
  // |lambda|^k. Rounding makes |Delta| ~ 1e-16 of it at a root: residuals are relative to it.
  double scale(std::complex<double> lambda) const;

  // Delta(sigma + mu) as a function of mu: its roots are Delta's roots minus sigma.
  QuasiPolynomial shifted(double sigma) const;
};

// The closed loop's quasi-polynomial for these gains (physical units) and delays.
QuasiPolynomial closedLoop(const Characteristic& ch, const Gains& g, const LoopDelay& d);

// L(lambda) = (1 + lambda tau/n)^(n+1) for a gamma kernel, 1 for the discrete one.
Polynomial kernelDenominator(const DelayKernel& k, double tau);

}  // namespace balance::sim
