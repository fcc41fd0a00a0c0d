#pragma once
// Gains that give the characteristic function a real root of maximal multiplicity.
//
// With a discrete delay tau, Delta(lambda) = P0(lambda) + e^(-lambda tau) c(lambda), where
// the m active gains enter c linearly. When they can make c ANY polynomial of degree < m
// (the coefficient matrix is square and invertible), the best one can do is known in
// structure: multiply by e^(lambda tau) and write g(lambda) = h(lambda) + c(lambda) with
// h = e^(lambda tau) P0. A root s of multiplicity m + 1 needs
//   c(lambda) = -sum_{k<m} h^(k)(s) (lambda - s)^k / k!       (the Taylor polynomial)  and
//   h^(m)(s) = e^(s tau) sum_i C(m, i) tau^(m-i) P0^(i)(s) = 0  (a polynomial in s).
// The largest real solution s is the candidate for the smallest achievable spectral abscissa
// (multiplicity-induced dominancy); whether s is really the rightmost root must be checked by
// computing the other roots, since for "intermediate" multiplicities it need not be (e.g.
// paper 000 model 1.2.2). Setting s = 0 gives the delay at which the design reaches the
// imaginary axis: the positive roots of sum_i C(m, i) i! p_i tau^(m-i) = 0.

#include <optional>
#include <string>
#include <vector>

#include "sim/analysis/characteristic.h"

namespace balance::sim {

struct MultipleRootDesign {
  double s = 0.0;       // 1/s, the multiple root
  int multiplicity = 0; // m + 1
  Gains gains;          // physical units
};

// Why a design does not exist for these active gains, or an empty string if it does.
std::string multipleRootObstacle(const Characteristic& reduced);

// The design at delay tau (> 0), or nothing if an obstacle exists or no real s solves the
// condition. `reduced` must hold exactly the active gains (Characteristic::reduced).
std::optional<MultipleRootDesign> maximalMultiplicityDesign(const Characteristic& reduced, double tau);

// Gains placing a root of multiplicity m (the number of active gains) at a chosen real s:
// c = -(Taylor polynomial of h at s, degree < m). Any s is possible; for s to the right of
// the maximal-multiplicity root the placed root is the candidate rightmost root (check it by
// counting roots). Less aggressive than the optimum, hence smaller, more robust gains.
std::optional<MultipleRootDesign> multipleRootDesignAt(const Characteristic& reduced, double tau,
                                                       double s);

// Delays (s) at which the maximal-multiplicity root sits at lambda = 0, ascending.
std::vector<double> multipleRootAtZeroDelays(const Characteristic& reduced);

}  // namespace balance::sim
