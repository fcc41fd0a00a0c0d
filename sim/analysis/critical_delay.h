#pragma once
// The critical delay of a model: the largest tau for which some gain set is stable
// (paper 000 sec. 3.4, 4.4, 5; paper 001 sec. 5).
//
// For each tau the best achievable spectral abscissa comes from sim/analysis/best_gains.h.
// With a verified maximal-multiplicity design that is the design's root s*(tau), a smooth
// function of tau: tau_crit is where s* = 0, found by bisection to 1e-12 (for a discrete delay
// it also solves sum_i C(m, i) i! p_i tau^(m-i) = 0, multiple_root.h). The design is then
// verified dominant just below tau_crit, and just above it both the design and a numerical
// search from it stay unstable. Without a usable design, each scanned tau gets a numerical
// search and tau_crit brackets the last delay where the search found a stable gain set: a
// lower bound on the true tau_crit.

#include <string>
#include <vector>

#include "sim/analysis/best_gains.h"
#include "sim/analysis/method.h"

namespace balance::sim {

struct CriticalDelay {
  DelayVerdict verdict = DelayVerdict::NeverStable;
  double tau_crit = 0.0;         // s (Critical)
  Method method = Method::None;  // MaximalMultiplicity or NumericalSearch
  BestStability below;           // just below tau_crit: the best gains there (see `below_margin`)
  BestStability above;           // at tau_crit (1 + 1e-3)
  double below_margin = 0.0;     // `below` is at tau_crit (1 - below_margin): the closest of 1e-3,
                                 // 1e-2, 0.05, 0.1, 0.2, 0.5 at which the design's stability
                                 // survives rounding (near tau_crit the (m+1)-fold root splits by
                                 // ~eps^(1/(m+1)), more than its distance from the axis)
  struct ScanPoint {
    double tau = 0.0;       // s
    double abscissa = 0.0;  // 1/s, best found
    bool verified = false;  // structured: the design verified dominant there
  };
  std::vector<ScanPoint> scan;
  std::string note;
};

struct CriticalDelaySpec {
  DelayKernel kernel;
  double dead_time = 0.0;  // s
  double tau_min = 1e-3;   // s, scan range (geometric)
  double tau_max = 10.0;   // s
  int scan_points = 25;
  SearchOptions search;
};

CriticalDelay criticalDelay(const Characteristic& reduced, const CriticalDelaySpec& s);

}  // namespace balance::sim
