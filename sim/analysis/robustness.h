#pragma once
// How thin is the stable set around a gain set? Near a critical delay the best gains sit on
// a root of high multiplicity, where any perturbation of size e moves roots by ~ e^(1/m):
// the stable set shrinks to a sliver that a human (or a grid, or a local optimizer) can miss.
// Measured two ways, in relative perturbations (gain_i -> gain_i (1 + t u_i)):
//   per gain: the interval of t (one gain alone, in [-1, 1]) that keeps stability;
//   directions: along seeded random unit directions u, the smallest t that loses it.
// Each boundary is found by a geometric scan from 1e-9 and bisection. The stability test is
// the caller's (the argument principle for the analogue loop, the spectral radius for the
// digital one).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/analysis/gain_axis.h"

namespace balance::sim {

using StabilityTest = std::function<bool(const Gains&)>;

struct GainTolerance {
  std::string gain;
  double value = 0.0;  // physical
  double lo = 0.0;     // relative change (< 0) down to which stability holds
  double hi = 0.0;     // relative change (> 0) up to which it holds
};

struct Robustness {
  bool stable = false;  // the gain set itself
  std::vector<GainTolerance> per_gain;
  double min_radius = 0.0;  // smallest destabilizing |t| over the directions
  double median_radius = 0.0;
  int directions = 0;
};

Robustness gainRobustness(const Gains& g, const std::vector<GainAxis>& gains,
                          const StabilityTest& stable, int directions, std::uint64_t seed);

}  // namespace balance::sim
