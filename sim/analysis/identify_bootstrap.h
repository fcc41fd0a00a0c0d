#pragma once
// The parametric bootstrap of subject identification (sim/analysis/identify.h): the closed
// loop re-simulated through sim::Simulation (same plant, visual delay, input path, initial
// state and length) with the fitted controller and the fitted AR noise in place of the
// subject, then refitted. Replicate r draws from its own generator (seed, r), so the result
// does not depend on how the replicates are shared among threads.

#include <Eigen/Core>
#include <vector>

#include "sim/analysis/identify_fit.h"

namespace balance::sim::identify_detail {

struct BootstrapDraws {
  std::vector<Eigen::VectorXd> params;  // per refitted replicate: [tau, theta..., lag]
  int failed = 0;                       // fell too early or could not be refitted
};

// The parameter vector of a fit, as the bootstrap collects it.
Eigen::VectorXd fitParams(const Fit& f);

// Replicate r's closed loop and perceived samples (exposed for tests).
TrialSamples simulateReplicate(const TrialSamples& trial, const std::vector<Term>& terms,
                               const FitSetup& s, const Fit& fit, std::uint64_t seed, int r);

BootstrapDraws bootstrap(const TrialSamples& trial, const std::vector<Term>& terms,
                         const FitSetup& s, const Fit& fit, const IdentifyOptions& o);

// The basic bootstrap interval 2 x^ - q_(1-a/2), 2 x^ - q_(a/2) of component i (a = 0.05).
Interval basicInterval(const BootstrapDraws& d, int i, double estimate);

}  // namespace balance::sim::identify_detail
