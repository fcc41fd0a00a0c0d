#pragma once
// The characteristic function of a linearized plant under a delayed PD law, built from the
// plant's linearization (M0, S0, b), not typed in per model:
//
//   Delta(lambda) = P0(lambda) + E(lambda) * sum_g gain_g B_g(lambda),
//
// E the delay kernel's transform (e^(-lambda tau), or (1 + lambda tau/n)^-(n+1)).
// With A(lambda) = M0 lambda^2 + S0:
//   torque/force:   Delta = det(A - E b k^T)       = det A - E k^T adj(A) b,
//   kinematic (the driven coordinate c obeys c^(r) = mv, r = 0, 1, 2):
//                   Delta = lambda^r det A_ff + E k^T adj(A_ff) a_fc,
// where k_i = P_i + D_i lambda and a_fc = M0_fc lambda^2 + S0_fc. Each B_g is a polynomial.
// With the hand's servo (sim/servo.h) the driven coordinate obeys S(lambda) c = g mv instead
// of lambda^r c = mv: angle S = (lambda + wn)^2, g = wn^2; velocity S = lambda (lambda + wn),
// g = wn; so Delta = S det A_ff + g E k^T adj(A_ff) a_fc.
// This reproduces paper 000 eq. 25 and 29 (with eq. 22's psi-dot read as psi-double-dot),
// paper 001 eq. 3.5 and paper 003 eq. 12; the tests compare them term by term.
//
// Coordinates without any active gain make the system marginal: under force control with
// only the stick's angle fed back, x drifts, and lambda^2 divides every term. reduced()
// divides such common factors lambda^k out (paper 001 eliminates x the same way) and records k.

#include <complex>
#include <string>
#include <vector>

#include "sim/actuation.h"
#include "sim/analysis/polynomial.h"
#include "sim/gains.h"
#include "sim/plant.h"
#include "sim/servo.h"

namespace balance::sim {

struct CharacteristicTerm {
  std::string gain;  // primary gain name (sim/gains.h)
  int coordinate;
  int order;     // 0 for P, 1 for D
  Polynomial B;  // includes the lambda of a D gain
};

enum class DelayType { Retarded, Neutral, Advanced };

struct Characteristic {
  Polynomial P0;
  std::vector<CharacteristicTerm> terms;  // one per primary gain, in gainTable order
  int removed_zero_roots = 0;             // lambda^k divided out by reduced()

  // Delta at lambda for the given gains and kernel value E = E(lambda).
  std::complex<double> operator()(std::complex<double> lambda, const Gains& g,
                                  std::complex<double> E) const;
  // The delayed part's polynomial sum_g gain_g B_g.
  Polynomial delayedPolynomial(const Gains& g) const;

  // Keeps the terms whose gain is active and divides out the largest lambda^k common to P0
  // and every kept term.
  Characteristic reduced(const std::vector<std::string>& active_gains) const;

  // Retarded when the delayed part has lower degree than P0, neutral when equal, advanced
  // when higher (the highest derivative carries the delay: paper 000 models 2.1.2, 2.2.2).
  DelayType type(const Gains& g) const;
};

// `servo` applies under angle and velocity control only; the default is the papers' ideal
// schemes.
Characteristic characteristic(const Plant& plant, Actuation a,
                              const ServoSpec& servo = ServoSpec{ServoKind::Ideal, kHandServoWn});

std::string delayTypeName(DelayType t);

}  // namespace balance::sim
