// The validation table of subject identification (issue 12): hundreds of seeded synthetic
// trials per case (tests/sim/analysis/identify_cases.h), each identified, and the figures
// the goals are stated in: the bias and 95th percentile of |tau_s error|, the 95th
// percentile of each gain's relative error, and the coverage of the 95 % intervals (the
// bootstrap's, and the profile likelihood's for tau_s) over the trials that ran the
// bootstrap. CPU-heavy: run it in the Release build, once.
//
//   identify_validation [--trials 200] [--replicates 200] [--coverage-trials 200]
//                       [--cases stick60,stick30,m142,wheel,noise03,lag,lagpd,gamma]
//                       [--threads 2] [--seed 1]
//
// Trials are shared among threads (each trial's bootstrap on one thread); every trial and
// replicate is seeded, so the table does not depend on the thread count.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "sim/analysis/quantile.h"
#include "tests/sim/analysis/identify_cases.h"

namespace balance::sim {
namespace {

struct TrialOutcome {
  bool fell = false;
  IdentifyResult r;
  bool with_ci = false;
};

bool covers(const Interval& i, double truth) {
  return i.lo <= truth && truth <= i.hi;
}

std::map<std::string, testing::IdentifyCase> allCases() {
  return {{"stick60", testing::stickCase(60)},
          {"stick30", testing::stickCase(30)},
          {"m142", testing::model142Case(60)},
          {"wheel", testing::wheelCase(60)},
          {"noise03", testing::slowNoiseCase(60)},
          {"lag", testing::lagCase(60, ControllerForm::PDLag)},
          {"lagpd", testing::lagCase(60, ControllerForm::PD)},
          {"gamma", testing::gammaCase(60)}};
}

void runCase(const testing::IdentifyCase& k, int trials, int replicates, int coverage_trials,
             int threads, std::uint64_t seed0) {
  std::vector<TrialOutcome> out(static_cast<std::size_t>(trials));
  std::atomic<int> next{0};
  const auto work = [&] {
    for (int i = next++; i < trials; i = next++) {
      const TrialSamples t = testing::caseTrial(k, seed0 + static_cast<std::uint64_t>(i));
      IdentifyOptions o = k.options;
      o.threads = 1;
      o.seed = 1000 + static_cast<std::uint64_t>(i);
      o.bootstrap = i < coverage_trials ? replicates : 0;
      TrialOutcome& x = out[static_cast<std::size_t>(i)];
      x.fell = std::isfinite(t.fall_time);
      x.r = identify(t, o);
      x.with_ci = o.bootstrap > 0;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();

  std::vector<double> tau_err, tau_abs;
  std::map<std::string, std::vector<double>> rel;
  std::map<std::string, int> cover;
  int ok = 0, fell = 0, with_ci = 0, tau_cover = 0, tau_prof = 0;
  std::map<std::string, int> verdicts;
  for (const TrialOutcome& x : out) {
    fell += x.fell;
    if (x.r.quality != IdentifyQuality::Ok) {
      ++verdicts[std::string(qualityName(x.r.quality))];
      continue;
    }
    ++ok;
    tau_err.push_back(x.r.tau_s - k.tau);
    tau_abs.push_back(std::abs(x.r.tau_s - k.tau));
    if (x.with_ci) {
      ++with_ci;
      tau_cover += covers(x.r.tau_ci, k.tau);
      tau_prof += covers(x.r.tau_profile, k.tau);
    }
    for (const auto& [name, truth] : k.gains) {
      const GainEstimate* g = testing::fittedGain(x.r, name);
      rel[name].push_back(std::abs(g->value / truth - 1.0));
      if (x.with_ci) cover[name] += covers(g->ci, truth);
    }
  }
  double mean = 0, var = 0;
  for (double e : tau_err) mean += e / static_cast<double>(tau_err.size());
  for (double e : tau_err) var += (e - mean) * (e - mean) / static_cast<double>(tau_err.size() - 1);
  std::ostringstream gains, cov;
  for (const auto& [name, truth] : k.gains) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%s %.2f", gains.str().empty() ? "" : ", ", name.c_str(),
                  100 * quantile(rel[name], 0.95));
    gains << buf;
    if (with_ci > 0) {
      std::snprintf(buf, sizeof buf, ", %s %.0f", name.c_str(), 100.0 * cover[name] / with_ci);
      cov << buf;
    }
  }
  std::string not_ok;
  for (const auto& [v, n] : verdicts) not_ok += " " + v + " " + std::to_string(n);
  std::printf("| %s | %d/%d%s%s | %.2f +- %.2f | %.2f | %s |", k.name.c_str(), ok, trials,
              fell > 0 ? (", fell " + std::to_string(fell)).c_str() : "", not_ok.c_str(),
              1e3 * mean, 1e3 * std::sqrt(var / std::max<std::size_t>(1, tau_err.size())),
              1e3 * quantile(tau_abs, 0.95), gains.str().c_str());
  if (with_ci > 0) {
    std::printf(" %d x %d | tau %.0f (profile %.0f)%s |\n", with_ci, replicates,
                100.0 * tau_cover / with_ci, 100.0 * tau_prof / with_ci, cov.str().c_str());
  } else {
    std::printf(" - | - |\n");
  }
  std::fflush(stdout);
}

}  // namespace
}  // namespace balance::sim

int main(int argc, char** argv) {
  int trials = 200, replicates = 200, coverage = -1, threads = 2;
  std::uint64_t seed = 1;
  std::string cases = "stick60,stick30,m142,wheel,noise03,lag,lagpd,gamma";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    const char* v = argv[i + 1];
    if (a == "--trials")
      trials = std::atoi(v);
    else if (a == "--replicates")
      replicates = std::atoi(v);
    else if (a == "--coverage-trials")
      coverage = std::atoi(v);
    else if (a == "--threads")
      threads = std::atoi(v);
    else if (a == "--seed")
      seed = std::strtoull(v, nullptr, 10);
    else if (a == "--cases")
      cases = v;
    else {
      std::fprintf(stderr, "identify_validation: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (coverage < 0) coverage = trials;
  const auto all = balance::sim::allCases();
  std::printf(
      "| case | identified / trials | bias tau_s (ms) +- SE | p95 abs tau_s error (ms) | p95 "
      "relative gain error (%%) | bootstrap trials x replicates | coverage of the 95 %% "
      "intervals (%%) |\n|---|---|---|---|---|---|---|\n");
  std::stringstream list(cases);
  for (std::string c; std::getline(list, c, ',');) {
    const auto it = all.find(c);
    if (it == all.end()) {
      std::fprintf(stderr, "identify_validation: unknown case %s\n", c.c_str());
      return 2;
    }
    balance::sim::runCase(it->second, trials, replicates, coverage, threads, seed);
  }
  return 0;
}
