#pragma once
// Gains that give the characteristic function a real root of maximal multiplicity.
//
// Write the closed loop's characteristic function divided by the kernel's transform as
//   Delta / E = g(lambda) + c(lambda),  g = e^(lambda h) H(lambda),
// with c = sum_g gain_g B_g the gains' polynomial, and, from sim/analysis/quasi_polynomial.h,
// H = P0 and h = tau + d for a discrete delay; H = P0 (1 + lambda tau/n)^(n+1) and h = d
// for the gamma kernel (d the dead time). When the m active gains can make c ANY polynomial
// of degree < m (their coefficient matrix is square and invertible), a root s of
// multiplicity m + 1 needs
//   c(lambda) = -sum_{k<m} g^(k)(s) (lambda - s)^k / k!       (the Taylor polynomial)  and
//   g^(m)(s) = e^(s h) sum_i C(m, i) h^(m-i) H^(i)(s) = 0      (a polynomial in s).
// The largest real solution s is the candidate for the smallest achievable spectral abscissa
// (multiplicity-induced dominancy); whether s is really the rightmost root must be checked by
// computing the other roots, since for "intermediate" multiplicities it need not be (e.g.
// paper 000 model 1.2.2).
//
// With no delay left (h = 0: a gamma kernel alone, or the sampled-data map's characteristic
// polynomial) the bound is a theorem: by Gauss-Lucas the roots of H^(m) = (H + c)^(m) lie in
// the convex hull of the roots of H + c, so no gains push every root left of (or, for the
// spectral radius, inside) the rightmost (largest) root of H^(m).
//
// Setting s = 0 gives the delay at which the design reaches the imaginary axis: for a
// discrete delay, the positive roots of sum_i C(m, i) i! p_i tau^(m-i) = 0.

#include <optional>
#include <string>
#include <vector>

#include "sim/analysis/characteristic.h"
#include "sim/analysis/quasi_polynomial.h"

namespace balance::sim {

struct MultipleRootDesign {
  double s = 0.0;        // 1/s, the multiple root
  int multiplicity = 0;  // m + 1 (maximal) or m (placed)
  Gains gains;           // physical units
};

// Why a design does not exist for these active gains, or an empty string if it does.
std::string multipleRootObstacle(const Characteristic& reduced);

// The design at discrete delay tau (> 0), or nothing if an obstacle exists or no real s
// solves the condition. `reduced` must hold exactly the active gains (Characteristic::reduced).
std::optional<MultipleRootDesign> maximalMultiplicityDesign(const Characteristic& reduced,
                                                            double tau);
// The same for any kernel and dead time (tau > 0 for a gamma kernel).
std::optional<MultipleRootDesign> maximalMultiplicityDesign(const Characteristic& reduced,
                                                            const LoopDelay& d);

// Gains placing a root of multiplicity m (the number of active gains) at a chosen real s:
// c = -(Taylor polynomial of g at s, degree < m). Any s is possible; for s to the right of
// the maximal-multiplicity root the placed root is the candidate rightmost root (check it by
// counting roots). Less aggressive than the optimum, hence smaller, more robust gains.
std::optional<MultipleRootDesign> multipleRootDesignAt(const Characteristic& reduced, double tau,
                                                       double s);
std::optional<MultipleRootDesign> multipleRootDesignAt(const Characteristic& reduced,
                                                       const LoopDelay& d, double s);

// Delays (s) at which the maximal-multiplicity root sits at lambda = 0, ascending (discrete
// delay).
std::vector<double> multipleRootAtZeroDelays(const Characteristic& reduced);

// The core, on a plain basis: H, h as above and one polynomial per gain.
// Real s solving g^(m)(s) = 0 (m = basis size), ascending.
std::vector<double> maximalMultiplicityRoots(const Polynomial& H, double h, int m);
// All roots of g^(m)(s) e^(-s h) (complex too): for h = 0 the Gauss-Lucas bound above.
std::vector<std::complex<double>> multiplicityConditionRoots(const Polynomial& H, double h, int m);
// Gain values x_g with g + sum x_g B_g having a root of multiplicity m at s, or nothing if
// the basis does not span the polynomials of degree < m.
std::optional<std::vector<double>> placeMultipleRoot(const Polynomial& H, double h,
                                                     const std::vector<Polynomial>& basis,
                                                     double s);

}  // namespace balance::sim
