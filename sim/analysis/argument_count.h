#pragma once
// The number of characteristic roots right of a vertical line Re lambda = sigma, by the
// argument principle, independently of any discretization: it checks the spectral method's
// verdicts (sim/analysis/spectrum.h).
//
// Shift lambda = sigma + mu (QuasiPolynomial::shifted) and count the roots of f(mu) =
// Q(mu) + e^(-mu h) R(mu) in the half-disk {Re mu > 0, |mu| < Omega}, where Omega is so
// large that |R| / |Q| <= rho < 1 on |mu| >= Omega, Re mu >= 0 (coefficient bounds), so no
// root lies beyond it. With real coefficients, going once around the half-disk,
//   N = (A - B) / pi,
// B = change of arg f(i omega) for omega from 0 to Omega (sampled finely enough that no
// turn is missed), A = change along the quarter circle from Omega to i Omega, which is exact:
//   A = sum_k [Arg(i Omega - z_k) - Arg(Omega - z_k)]  (z_k the roots of Q, |z_k| < Omega/2)
//       + Arg T(i Omega) - Arg T(Omega),   T = 1 + e^(-mu h) R/Q  (|T - 1| < 1: no winding).
// This holds for retarded functions and for neutral ones whose difference operator is
// strongly stable right of sigma (e^(-sigma h) |r_n/q_n| < 1); otherwise there are
// infinitely many roots right of sigma.

#include "sim/analysis/quasi_polynomial.h"

namespace balance::sim {

struct ArgumentCount {
  int right = 0;         // roots with Re lambda > sigma; -1 = infinitely many
  bool on_line = false;  // Delta vanishes on the line (to 1e-12 of its terms): count undefined
  bool valid = true;     // false if the count did not come out as an integer
  int samples = 0;       // evaluations along the line
};

ArgumentCount countRootsRightOf(const QuasiPolynomial& f, double sigma = 0.0);

}  // namespace balance::sim
