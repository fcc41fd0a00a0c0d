#include "sim/analysis/psychometric_bootstrap.h"

#include <algorithm>
#include <cmath>

#include "sim/analysis/quantile.h"
#include "sim/parallel.h"
#include "sim/rng.h"

namespace balance::sim {

namespace {

std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t index) {
  return seed ^ (0x9e3779b97f4a7c15ULL * (index + 1));
}

PsychometricInterval percentile(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {sortedQuantile(v, 0.025), sortedQuantile(v, 0.975)};
}

}  // namespace

int binomialDraw(int n, double p, std::uint64_t seed, std::uint64_t index) {
  Rng rng(streamSeed(seed, index));
  int k = 0;
  for (int i = 0; i < n; ++i) k += rng.uniform() < p ? 1 : 0;
  return k;
}

PsychometricBootstrap bootstrapPsychometric(const std::vector<StimulusLevel>& data,
                                            const PsychometricOptions& o,
                                            const PsychometricFit& fit,
                                            const PsychometricBootstrapOptions& b) {
  PsychometricBootstrap out;
  out.replicates = std::max(0, b.replicates);
  out.seed = b.seed;
  if (out.replicates == 0) return out;
  const auto n = static_cast<std::size_t>(out.replicates);
  std::vector<PsychometricFit> reps(n);
  parallelFor(out.replicates, b.threads, [&](int r) {
    std::vector<StimulusLevel> d = data;
    // One stream per replicate: level i draws from (seed of r, i).
    const std::uint64_t rs = streamSeed(b.seed, static_cast<std::uint64_t>(r));
    for (std::size_t i = 0; i < d.size(); ++i) {
      d[i].k =
          binomialDraw(d[i].n, successProbability(fit.shape, fit.guess, fit.lapse, d[i].x), rs, i);
    }
    reps[static_cast<std::size_t>(r)] = fitPsychometric(d, o);
  });
  std::vector<double> t50(n), t75(n), w(n), lapse(n), guess(n);
  int worse = 0;
  double mean = 0.0;
  for (std::size_t r = 0; r < n; ++r) {
    t50[r] = reps[r].threshold50;
    t75[r] = reps[r].threshold75;
    w[r] = reps[r].width;
    lapse[r] = reps[r].lapse;
    guess[r] = reps[r].guess;
    worse += reps[r].deviance >= fit.deviance ? 1 : 0;
    out.at_bound += reps[r].at_bound ? 1 : 0;
    mean += t50[r] / static_cast<double>(n);
  }
  double ss = 0.0;
  for (double v : t50) ss += (v - mean) * (v - mean);
  out.threshold50_sd = n > 1 ? std::sqrt(ss / static_cast<double>(n - 1)) : std::nan("");
  out.threshold50_draws = t50;
  out.threshold50 = percentile(t50);
  out.threshold75 = percentile(t75);
  out.width = percentile(w);
  out.lapse = percentile(lapse);
  out.guess = percentile(guess);
  out.deviance_p = static_cast<double>(worse) / static_cast<double>(n);
  return out;
}

}  // namespace balance::sim
