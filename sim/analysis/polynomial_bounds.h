#pragma once
// Proofs that no gain set stabilizes a loop without delay, whose characteristic function
// Delta = P0 + sum_g gain_g B_g is a polynomial with coefficients affine in the gains.
//
// Gauss-Lucas bound: if the gains only reach the coefficients of degree < m' (every B_g has
// degree < m' <= deg P0), Delta^(m') = P0^(m') for all gains, and its roots lie in the convex
// hull of Delta's; so max Re(roots of P0^(m')) bounds the spectral abscissa from below. For
// paper 000 model 1.2.1 (lambda^3 + g (Dx lambda + Px)) and 1.3.1 (lambda^4 + ...) the bound
// is 0: the roots' centroid cannot leave the axis.
//
// Hurwitz sign obstruction: a Hurwitz polynomial of degree d has all coefficients of degree
// <= d nonzero and of one sign. If two coefficients depend on the gains through the same
// affine form, a_i = alpha_i + beta_i l(g), a_j = alpha_j + beta_j l(g) with beta_i beta_j < 0,
// then a_i + c a_j (c = -beta_i / beta_j > 0) is the constant alpha_i + c alpha_j: if it is
// <= 0 they cannot both be > 0, if >= 0 not both < 0. When each sign pattern is excluded by
// some pair, no gain set with a closed loop of degree >= max(i, j) is stable (paper 000
// models 2.1.1, 2.2.1, 2.3.1: Routh's necessary condition fails).

#include <string>

#include "sim/analysis/characteristic.h"

namespace balance::sim {

struct NoDelayBound {
  bool applies = false;
  int m = 0;           // the gains reach coefficients below m
  double bound = 0.0;  // 1/s, max Re of the roots of P0^(m)
};

NoDelayBound gaussLucasBound(const Characteristic& reduced);

// The obstruction in words ("a3 = 0.52 Dx and a1 = -1.9 Dx ..."), or empty if none is found.
std::string hurwitzSignObstruction(const Characteristic& reduced);

}  // namespace balance::sim
