#pragma once
// Best gains and the critical delay under digital control (paper 003 sec. 2.2): the
// sampled-data map G(K) (sim/analysis/sampled_map.h) is stable iff its spectral radius is
// below 1.
//
// Its characteristic polynomial is affine in the gains (K enters one row of G, or a rank-one
// term): p(z) = p0(z) + sum_g gain_g b_g(z). When the m gains make sum_g gain_g b_g ANY
// polynomial of degree < m, Gauss-Lucas bounds every gain set: the roots of
// p^(m) = p0^(m) lie in the convex hull of p's roots, hence inside the disc of p's spectral
// radius, so rho(p) >= rho(p0^(m)). If p0^(m)'s largest root s is real, the gains putting an
// (m+1)-fold root at s attain the bound (checked by computing the multipliers): a proven
// optimum. For the reaction wheel (p of degree 4, three gains) p0''' is linear and its root is
// the mean of the four multipliers, trace(Phi)/4 = (2 cosh(alpha T) + 1)/4; that equals 1
// at T = arccosh(3/2) / alpha, the digital critical delay when the delay is one period.

#include <optional>
#include <string>
#include <vector>

#include "sim/analysis/gain_axis.h"
#include "sim/analysis/gain_search.h"
#include "sim/analysis/method.h"
#include "sim/analysis/polynomial.h"
#include "sim/analysis/stability_chart.h"

namespace balance::sim {

struct DigitalCharacteristic {
  Polynomial p0;                // det(z I - G(0))
  std::vector<Polynomial> b;    // per active gain (physical unit)
  std::vector<GainAxis> gains;  // the active gains, in the order of b
  int dropped = 0;              // unobserved components set aside (multipliers at 1)
};

DigitalCharacteristic digitalCharacteristic(const Plant& plant, Actuation a,
                                            const std::vector<std::string>& active,
                                            const Sampling& s);

struct DigitalBest {
  Gains gains;
  double radius = 0.0;  // spectral radius at the gains
  double bound = 0.0;   // Gauss-Lucas bound rho(p0^(m)) (structured), else 0
  bool structured = false;
  bool proven = false;           // the bound is attained (within 1e-6)
  Method method = Method::None;  // MaximalMultiplicity or NumericalSearch
};

DigitalBest bestDigital(const Plant& plant, Actuation a, const std::vector<std::string>& active,
                        const Sampling& s, const SearchOptions& o);

struct DigitalCritical {
  DelayVerdict verdict = DelayVerdict::NeverStable;  // over the scanned periods
  bool found = false;                                // verdict == Critical
  double period_crit = 0.0;  // s, with the delay equal to delay_steps periods
  DigitalBest below;         // at period_crit (1 - 1e-2); if proven, its radius is the bound
  Method method = Method::None;
  std::string note;
};

// Scans the sampling period T (the delay d T with d fixed) and bisects where the best
// spectral radius reaches 1.
DigitalCritical criticalSamplingPeriod(const Plant& plant, Actuation a,
                                       const std::vector<std::string>& active, int delay_steps,
                                       double T_min, double T_max, const SearchOptions& o);

}  // namespace balance::sim
