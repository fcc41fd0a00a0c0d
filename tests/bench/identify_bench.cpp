// Speed of subject identification (issue 12), against a baseline in the same run: a bare
// simulation of the same trial (the stick, l = 1 m, force, 60 s at 1 kHz with the model
// subject and 0.1 s coloured noise; tests/sim/analysis/identify_cases.h).
//   - the point estimate (pd, AR noise, held-out refit, profile interval): goal <= 0.2 s;
//   - with 200 bootstrap replicates on both cores: goal <= 10 s;
//   - the fit placed on the chart (rightmost root, margins along P and D, tau_crit, the stable
//     fraction of 200 replicates; sim/analysis/identify_chart.h): no goal, reported beside.
// Run: build/rel/tests/bench/identify_bench

#include <benchmark/benchmark.h>

#include "sim/analysis/identify.h"
#include "sim/analysis/identify_chart.h"
#include "tests/sim/analysis/identify_cases.h"

namespace balance::sim {
namespace {

const TrialSamples& trial() {
  static const TrialSamples t = testing::caseTrial(testing::stickCase(60), 1);
  return t;
}

void BM_BaselineSimulate60s(benchmark::State& st) {
  const testing::IdentifyCase k = testing::stickCase(60);
  for (auto _ : st) {
    TrialConfig c = k.truth;
    benchmark::DoNotOptimize(recordModelTrial(resolve(c), c.duration).steps());
  }
}
BENCHMARK(BM_BaselineSimulate60s)->Unit(benchmark::kMillisecond);

void BM_PointEstimate60s(benchmark::State& st) {
  IdentifyOptions o = testing::stickCase(60).options;
  o.bootstrap = 0;
  for (auto _ : st) benchmark::DoNotOptimize(identify(trial(), o).tau_s);
}
BENCHMARK(BM_PointEstimate60s)->Unit(benchmark::kMillisecond);

void BM_Bootstrap200BothCores(benchmark::State& st) {
  IdentifyOptions o = testing::stickCase(60).options;
  o.bootstrap = 200;
  o.threads = 2;
  for (auto _ : st) benchmark::DoNotOptimize(identify(trial(), o).tau_ci.lo);
}
BENCHMARK(BM_Bootstrap200BothCores)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_PlaceOnChartWith200Replicates(benchmark::State& st) {
  IdentifyOptions o = testing::stickCase(60).options;
  o.bootstrap = 200;
  o.threads = 2;
  static const IdentifyResult r = identify(trial(), o);
  for (auto _ : st) benchmark::DoNotOptimize(placeOnChart(trial(), r).stable_fraction);
}
BENCHMARK(BM_PlaceOnChartWith200Replicates)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace balance::sim

BENCHMARK_MAIN();
