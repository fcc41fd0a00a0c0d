// The validation table of the psychometric fits (issue 13): seeded simulated observers whose
// psychometric function is known, each fitted as `balancelab analyze subject` fits (logistic,
// guess 0, lapse fitted in [0, 0.1]) with both interval methods: the 95 % parametric-bootstrap
// percentile intervals around the maximum-likelihood fit (and the basic intervals of the same
// replicates), and the 95 % credible intervals of the grid posterior with psignifit 4's priors
// (sim/analysis/psychometric_posterior.h) around its marginal medians (and its grid MAP), and the
// figures the goals are stated in: the bias of the 50 % threshold relative to the function's
// spread (its 5-95 % width; goal < 5 %) and the coverage of the 95 % intervals of the 50 % and
// 75 % thresholds (goal 93-97 %). Two designs:
//   constant  method of constant stimuli: 7 levels 0.05-0.25 s, 20 trials each (140 trials)
//   staircase the bundled staircase of protocols/library/stick-critical-delay.toml (1-up/
//             1-down on the visual delay, steps 0.04/0.02/0.01 s, 12 reversals or 60 trials),
//             driven by the real protocols::Staircase; the observer's outcome at each level
//             drawn from its function, the fit on the levels it visited. Beside it the
//             staircase's own estimate (mean of the last 8 reversals).
// The observer: success falls with the delay, a decreasing logistic with threshold 0.15 s
// (constant; 0.04 s for the staircase, about the bundled model subject's limit), scale beta
// (0.02 s: width 2 ln 19 beta = 0.118 s; 0.01 s for the staircase), lapse 0.02, guess 0.
// CPU-heavy: run it in the Release build.
//
//   psychometric_validation [--observers 500] [--replicates 1000] [--threads 2] [--seed 1]
//                           [--designs constant,staircase] [--intervals bootstrap,bayes]
//                           [--stop-reversals N]
// --stop-reversals replaces the bundled staircase's stop rule (12 reversals; its 60-trial cap
// stays), to measure what a longer staircase buys.
//
// Observers are shared among threads (each observer's bootstrap on one thread); every
// observer and replicate is seeded, so the table does not depend on the thread count.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "protocols/protocol_parser.h"
#include "protocols/staircase.h"
#include "sim/analysis/psychometric.h"
#include "sim/analysis/psychometric_bootstrap.h"
#include "sim/analysis/psychometric_posterior.h"
#include "sim/analysis/quantile.h"
#include "sim/rng.h"

namespace balance::sim {
namespace {

struct Design {
  std::string name;
  PsychometricShape truth;
  double lapse = 0.02;
  bool staircase = false;
};

struct Outcome {
  PsychometricFit fit;
  PsychometricBootstrap boot;
  PsychometricPosterior post;
  double staircase_estimate = NAN;
  int trials = 0;
};

// Which intervals a run computes.
struct Methods {
  bool bootstrap = true, bayes = true;
};

double mean(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return x.empty() ? NAN : s / static_cast<double>(x.size());
}

double sd(const std::vector<double>& x) {
  const double m = mean(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return x.size() < 2 ? NAN : std::sqrt(s / static_cast<double>(x.size() - 1));
}

bool covers(const PsychometricInterval& i, double v) {
  return i.lo <= v && v <= i.hi;
}

// One observer's data: binary outcomes drawn from the true function.
std::vector<StimulusLevel> observe(const Design& d, const protocols::StaircaseSpec& spec,
                                   std::uint64_t seed, double* staircase_estimate) {
  Rng rng(seed);
  const auto p = [&](double x) { return successProbability(d.truth, 0.0, d.lapse, x); };
  if (!d.staircase) {
    std::vector<StimulusLevel> out;
    for (int i = 0; i < 7; ++i) {
      const double x = 0.05 + 0.2 * i / 6.0;
      StimulusLevel l{x, 20, 0};
      for (int t = 0; t < l.n; ++t) l.k += rng.uniform() < p(x) ? 1 : 0;
      out.push_back(l);
    }
    return out;
  }
  protocols::Staircase s(spec);
  std::vector<BinaryTrial> trials;
  while (!s.done()) {
    const double x = s.level();
    const bool ok = rng.uniform() < p(x);
    trials.push_back({x, ok});
    s.record(ok);
  }
  *staircase_estimate = s.estimate();
  return poolLevels(trials);
}

// One observer's point estimates of the 50 % and 75 % thresholds and their 95 % intervals.
struct Estimate {
  double t50, t75;
  PsychometricInterval i50, i75;
};

// The basic interval (2 theta^ - q_97.5, 2 theta^ - q_2.5) from a percentile interval.
PsychometricInterval basicOf(double point, const PsychometricInterval& i) {
  return {2 * point - i.hi, 2 * point - i.lo};
}

// One row of the table: a method's estimates of every observer, `pick(outcome)`.
template <class Pick>
void printRow(const Design& d, const char* method, const std::vector<Outcome>& out, Pick pick) {
  const double t50 = thresholdOf(d.truth, 0.5), t75 = thresholdOf(d.truth, 0.75);
  const double width = widthOf(d.truth);
  std::vector<double> e50, e75, w50, st, trials;
  int c50 = 0, c75 = 0, bound = 0, below = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Estimate r = pick(out[i]);
    e50.push_back(r.t50 - t50);
    e75.push_back(r.t75 - t75);
    w50.push_back(r.i50.hi - r.i50.lo);
    c50 += covers(r.i50, t50);
    c75 += covers(r.i75, t75);
    below += r.i50.hi < t50;  // the interval entirely below the truth
    bound += out[i].fit.at_bound;
    trials.push_back(out[i].trials);
    if (std::isfinite(out[i].staircase_estimate)) st.push_back(out[i].staircase_estimate - t50);
  }
  const double n = static_cast<double>(out.size());
  std::printf(
      "| %s | %s | %zu | %.1f | %.4f s | %.4f s | %+.1f %% | %.1f %% | %.1f %% | %.1f %% | %.4f s "
      "| %.1f %% |",
      d.name.c_str(), method, out.size(), mean(trials), t50, width, 100 * mean(e50) / width,
      100 * sd(e50) / width, 100 * c50 / n, 100 * c75 / n, quantile(w50, 0.5), 100 * bound / n);
  if (!st.empty()) {
    std::printf(" %+.1f %% (SD %.1f %%) |", 100 * mean(st) / width, 100 * sd(st) / width);
  } else {
    std::printf(" - |");
  }
  std::printf("\n");
  std::fprintf(stderr,
               "%s, %s: coverage Monte Carlo SE %.1f %%; threshold75 bias %+.1f %% of width; "
               "50 %% interval below the truth %.1f %%, above %.1f %%\n",
               d.name.c_str(), method, 100 * std::sqrt(0.95 * 0.05 / n), 100 * mean(e75) / width,
               100 * below / n, 100 * (n - c50 - below) / n);
  std::fflush(stdout);
}

void runDesign(const Design& d, const protocols::StaircaseSpec& spec, int observers, int replicates,
               int threads, std::uint64_t seed0, Methods m) {
  std::vector<Outcome> out(static_cast<std::size_t>(observers));
  std::atomic<int> next{0};
  PsychometricOptions o;  // analyze subject's defaults
  o.decreasing = true;
  const auto work = [&] {
    for (int i = next++; i < observers; i = next++) {
      Outcome& x = out[static_cast<std::size_t>(i)];
      const auto data =
          observe(d, spec, seed0 + static_cast<std::uint64_t>(i), &x.staircase_estimate);
      for (const auto& l : data) x.trials += l.n;
      x.fit = fitPsychometric(data, o);
      if (m.bootstrap) {
        PsychometricBootstrapOptions b;
        b.replicates = replicates;
        b.seed = 1000 + static_cast<std::uint64_t>(i);
        x.boot = bootstrapPsychometric(data, o, x.fit, b);
      }
      if (m.bayes) x.post = posteriorPsychometric(data, o);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();

  if (m.bootstrap) {
    printRow(d, "bootstrap (ML point)", out, [](const Outcome& x) {
      return Estimate{x.fit.threshold50, x.fit.threshold75, x.boot.threshold50, x.boot.threshold75};
    });
    printRow(d, "basic bootstrap (ML point)", out, [](const Outcome& x) {
      return Estimate{x.fit.threshold50, x.fit.threshold75,
                      basicOf(x.fit.threshold50, x.boot.threshold50),
                      basicOf(x.fit.threshold75, x.boot.threshold75)};
    });
  }
  if (m.bayes) {
    printRow(d, "bayes (posterior median)", out, [](const Outcome& x) {
      return Estimate{x.post.threshold50, x.post.threshold75, x.post.threshold50_ci,
                      x.post.threshold75_ci};
    });
    printRow(d, "bayes (grid MAP point)", out, [](const Outcome& x) {
      return Estimate{x.post.map_threshold50, x.post.map_threshold75, x.post.threshold50_ci,
                      x.post.threshold75_ci};
    });
  }
}

int run(int argc, char** argv) {
  int observers = 500, replicates = 1000, threads = 2;
  std::uint64_t seed = 1;
  std::string designs = "constant,staircase";
  std::string intervals = "bootstrap,bayes";
  int stop_reversals = 0;  // 0: the bundled protocol's
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--observers")
      observers = std::atoi(v.c_str());
    else if (k == "--replicates")
      replicates = std::atoi(v.c_str());
    else if (k == "--threads")
      threads = std::atoi(v.c_str());
    else if (k == "--seed")
      seed = std::strtoull(v.c_str(), nullptr, 10);
    else if (k == "--designs")
      designs = v;
    else if (k == "--intervals")
      intervals = v;
    else if (k == "--stop-reversals")
      stop_reversals = std::atoi(v.c_str());
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  const protocols::Protocol bundled = protocols::loadProtocolOrThrow(
      std::string(BALANCE_SOURCE_DIR) + "/protocols/library/stick-critical-delay.toml");
  protocols::StaircaseSpec spec;
  for (const auto& b : bundled.blocks) {
    if (b.staircase) spec = *b.staircase;
  }
  if (stop_reversals > 0) spec.stop_reversals = stop_reversals;
  Methods m;
  m.bootstrap = intervals.find("bootstrap") != std::string::npos;
  m.bayes = intervals.find("bayes") != std::string::npos;
  std::printf(
      "seed %llu, %d bootstrap replicates per observer (percentile intervals); staircase stops "
      "after %d reversals or %d trials\n\n",
      static_cast<unsigned long long>(seed), replicates, spec.stop_reversals, spec.max_trials);
  std::printf(
      "| design | interval | observers | trials (mean) | true 50 %% threshold | width (5-95 %%) | "
      "bias of the 50 %% threshold / width | SD / width | coverage 50 %% | coverage 75 %% "
      "| median 95 %% interval (50 %%) | ML fits at a bound | staircase estimate - threshold, / "
      "width |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  Design constant{"constant", {}, 0.02, false};
  constant.truth = {PsychometricModel::Logistic, true, 0.15, 0.02};
  Design stair{"staircase", {}, 0.02, true};
  stair.truth = {PsychometricModel::Logistic, true, 0.04, 0.01};
  if (designs.find("constant") != std::string::npos)
    runDesign(constant, spec, observers, replicates, threads, seed, m);
  if (designs.find("staircase") != std::string::npos)
    runDesign(stair, spec, observers, replicates, threads, seed + 100000, m);
  return 0;
}

}  // namespace
}  // namespace balance::sim

int main(int argc, char** argv) {
  return balance::sim::run(argc, argv);
}
