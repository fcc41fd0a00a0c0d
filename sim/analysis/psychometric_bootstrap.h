#pragma once
// 95 % intervals for a psychometric fit (sim/analysis/psychometric.h) by the parametric
// bootstrap (Wichmann & Hill, Percept. Psychophys. 63 (2001) 1314; Palamedes'
// PAL_PFML_BootstrapParametric): at every level the fitted P(x) draws k* ~ Binomial(n, P(x))
// with the same n, the function is refitted with the same options, and the interval is the
// 2.5 and 97.5 percentiles of the replicates' values (the percentile interval). The design is
// held fixed, so for staircase data (whose levels depend on the outcomes) the interval is
// conditional on the levels the staircase visited; the validation benchmark
// (tests/bench/psychometric_validation.cpp) measures what that does to the coverage.
//
// The deviance's p-value is the fraction of replicates whose deviance is at least the data's.
//
// Seeded: replicate r draws from its own generator (seed, r), and the replicates are shared
// among threads, so the result does not depend on the thread count.

#include <cstdint>
#include <limits>
#include <vector>

#include "sim/analysis/psychometric.h"

namespace balance::sim {

struct PsychometricInterval {
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
};

struct PsychometricBootstrapOptions {
  int replicates = 1000;
  std::uint64_t seed = 1;
  int threads = 1;
};

struct PsychometricBootstrap {
  int replicates = 0;
  std::uint64_t seed = 0;
  PsychometricInterval threshold50, threshold75, width, lapse, guess;
  double threshold50_sd = std::numeric_limits<double>::quiet_NaN();  // replicates' SD
  double deviance_p = std::numeric_limits<double>::quiet_NaN();
  int at_bound = 0;                       // replicates whose fit ended at a bound of alpha or beta
  std::vector<double> threshold50_draws;  // in replicate order
};

// Binomial(n, p) from n uniforms of a generator seeded by (seed, index): what the bootstrap
// and the validation benchmark draw with.
int binomialDraw(int n, double p, std::uint64_t seed, std::uint64_t index);

PsychometricBootstrap bootstrapPsychometric(const std::vector<StimulusLevel>& data,
                                            const PsychometricOptions& o,
                                            const PsychometricFit& fit,
                                            const PsychometricBootstrapOptions& b);

}  // namespace balance::sim
