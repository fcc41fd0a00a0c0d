#pragma once
// The best achievable stability at one delay: over all the active gains, the smallest
// spectral abscissa (rightmost root's real part), with the gains that achieve it.
//
// Where the gains make the delayed term an arbitrary polynomial (sim/analysis/multiple_root.h)
// the candidate is the root of maximal multiplicity m+1; it is accepted as the optimum only
// after verification: the spectrum shows it as a cluster of m+1 roots (winding number), and
// the argument principle finds no root right of it (dominance). With no delay left (gamma
// kernel alone) Gauss-Lucas makes the candidate a proven lower bound. Where the structure is
// missing or the candidate is not dominant (paper 000 models 1.2.2, 1.3.2), a multi-start
// numerical search (sim/analysis/gain_search.h) seeded by the candidate reports the best value
// it found, which bounds the optimum from above.

#include <string>
#include <vector>

#include "sim/analysis/characteristic.h"
#include "sim/analysis/gain_search.h"
#include "sim/analysis/method.h"
#include "sim/analysis/multiple_root.h"
#include "sim/analysis/quasi_polynomial.h"

namespace balance::sim {

struct BestStability {
  double tau = 0.0;              // s, the kernel's tau
  Gains gains;                   // physical units
  double abscissa = 0.0;         // 1/s, rightmost root at the gains (for the design: its s)
  Method method = Method::None;  // MaximalMultiplicity or NumericalSearch
  bool structured = false;       // a maximal-multiplicity design exists at this delay
  double design_s = 0.0;         // 1/s, its root (if structured)
  int multiplicity = 0;          // m + 1 (if structured)
  bool dominant = false;         // the design's root verified rightmost
  double lower_bound = -1e300;   // 1/s, a proven bound on every gain set (Gauss-Lucas), if any
  bool proven = false;           // lower_bound is proven and attained by `gains`
  int unstable =
      -1;  // roots right of 0 at the gains, by the argument principle (-1: unknown/infinite)
  int evaluations = 0;  // spectra computed by the numerical search
};

// Typical size of each active gain (physical units per unit search coordinate): the gain
// whose term balances P0 at the loop's characteristic frequency.
std::vector<double> gainScales(const Characteristic& reduced, const LoopDelay& d);

// Rightmost root's real part for gains x (search coordinates) of the reduced function;
// +infinity for an advanced function, the chain's asymptote for a strongly unstable neutral
// one (so a search is pushed back towards strong stability).
double abscissaObjective(const Characteristic& reduced, const LoopDelay& d,
                         const std::vector<double>& scales, const std::vector<double>& x);

// Verifies a maximal-multiplicity design (see above).
bool designIsDominant(const Characteristic& reduced, const LoopDelay& d,
                      const MultipleRootDesign& design);

BestStability bestStability(const Characteristic& reduced, const LoopDelay& d,
                            const SearchOptions& o, bool search_even_if_dominant = false);

// Gains from search coordinates and back.
Gains gainsFromSearch(const Characteristic& reduced, const std::vector<double>& scales,
                      const std::vector<double>& x);
std::vector<double> searchFromGains(const Characteristic& reduced,
                                    const std::vector<double>& scales, const Gains& g);

}  // namespace balance::sim
