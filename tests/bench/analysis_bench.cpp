// Speed of the stability-analysis engine (issue 3), with a baseline in the same process so the
// figures can be quoted as ratios on a shared, noisy machine: one rightmost-root computation
// of the stick (the unit a chart repeats per grid point).
//   - the stick chart of paper 001 (m = 0.1 kg, l = 0.3 m, tau = 0.05 s, P in [0.75, 1.75]
//     N/rad, D in [0, 0.2] N s/rad, eq. 2.6 gains): 50 x 50 on one thread (goal: well under a
//     second) and 200 x 200 on both cores;
//   - the paper 003 Fig. 8 sweep (reaction wheel, T = tau = 0.04 s, dpsi = 0.2, pphi in
//     [0, 150], dphi in [0, 25], 90 s per point, fail at 20 deg) with saturation Q_max =
//     53.7 N mm and quantization Q_qs = 0.537 N mm, 200 x 200 on both cores.
// Run: build/<dir>/tests/bench/analysis_bench

#include <benchmark/benchmark.h>

#include <utility>

#include "sim/analysis/delay_volume.h"
#include "sim/analysis/spectrum.h"
#include "sim/analysis/stability_chart.h"
#include "sim/analysis/sweep.h"
#include "sim/plant_registry.h"

namespace balance::sim {
namespace {

const Plant& stick() {
  static const auto p = makePlant(PlantKind::StickCart);
  return *p;
}

ChartSpec stickChart(int n, int threads) {
  ChartSpec s;
  s.ch = characteristic(stick(), Actuation::Effort);
  s.plant = &stick();
  s.actuation = Actuation::Effort;
  s.fixed = Gains{};  // Px = Dx = 0: the paper's stick, the cart's position not fed back
  s.x = {gainAxis(stick(), Actuation::Effort, "P"), 0.75, 1.75, n};
  s.y = {gainAxis(stick(), Actuation::Effort, "D"), 0.0, 0.2, n};
  s.delay = LoopDelay{DelayKernel{}, 0.05, 0.0};
  s.threads = threads;
  return s;
}

void BM_BaselineOneStickSpectrum(benchmark::State& st) {
  const ChartSpec s = stickChart(2, 1);
  const Characteristic ch = s.ch.reduced({"P", "D"});
  Gains g = s.fixed;
  gainRef(g, s.x.gain) = 1.2;
  gainRef(g, s.y.gain) = 0.1;
  SpectrumOptions o;
  o.clusters = false;
  for (auto _ : st) {
    const Spectrum sp = rightmostRoots(closedLoop(ch, g, s.delay), o);
    benchmark::DoNotOptimize(sp.abscissa);
  }
}
BENCHMARK(BM_BaselineOneStickSpectrum)->Unit(benchmark::kMicrosecond);

// The three charts of docs/analysis.md's benchmark table, by either method.
ChartSpec namedChart(int which, int n, int threads, ChartMethod method) {
  static const auto ball = makePlant(PlantKind::BallBeam);
  static const auto wheel = makePlant(PlantKind::ReactionWheel);
  ChartSpec s;
  if (which == 0) {
    s = stickChart(n, threads);
  } else if (which == 1) {  // model 1.4.2, tau = 0.08 s, the quintuple-root design's Ppsi, Dpsi
    s.plant = ball.get();
    s.actuation = Actuation::Effort;
    s.ch = characteristic(*ball, Actuation::Effort);
    s.fixed = makeGains(*ball, Actuation::Effort, {{"Ppsi", 16.306}, {"Dpsi", 4.420}});
    s.x = {gainAxis(*ball, Actuation::Effort, "Px"), -30.0, 0.0, n};
    s.y = {gainAxis(*ball, Actuation::Effort, "Dx"), -10.0, 0.0, n};
    s.delay = LoopDelay{DelayKernel{}, 0.08, 0.0};
  } else {  // the reaction wheel, analogue, tau = 0.04 s, dpsi = 0.2 (paper 003 Fig. 5's window)
    s.plant = wheel.get();
    s.actuation = Actuation::Effort;
    s.ch = characteristic(*wheel, Actuation::Effort);
    s.fixed = makeGains(*wheel, Actuation::Effort, {{"dpsi", 0.2}});
    s.x = {gainAxis(*wheel, Actuation::Effort, "pphi"), 0.0, 150.0, n};
    s.y = {gainAxis(*wheel, Actuation::Effort, "dphi"), 0.0, 25.0, n};
    s.delay = LoopDelay{DelayKernel{}, 0.04, 0.0};
  }
  s.threads = threads;
  s.method = method;
  return s;
}

// Args: chart (0 stick, 1 model 1.4.2, 2 reaction wheel), points per axis, threads, method
// (0 continuation, 1 from scratch).
void BM_Chart(benchmark::State& st) {
  const ChartSpec s = namedChart(
      static_cast<int>(st.range(0)), static_cast<int>(st.range(1)), static_cast<int>(st.range(2)),
      st.range(3) == 0 ? ChartMethod::Continuation : ChartMethod::Scratch);
  int continued = 0;
  for (auto _ : st) {
    const ChartResult r = stabilityChart(s);
    continued = r.continued;
    benchmark::DoNotOptimize(r.cells.data());
  }
  st.counters["points"] = static_cast<double>(st.range(1) * st.range(1));
  st.counters["continued"] = continued;
}
BENCHMARK(BM_Chart)
    ->ArgNames({"chart", "n", "threads", "scratch"})
    ->Apply([](benchmark::internal::Benchmark* b) {
      // Each chart at 50 x 50 on one thread and 200 x 200 on two, from scratch then continued.
      for (int chart : {0, 1, 2}) {
        for (auto [n, threads] : {std::pair{50, 1}, std::pair{200, 2}}) {
          for (int scratch : {1, 0}) b->Args({chart, n, threads, scratch});
        }
      }
    })
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Sharding's cost in compute: the 200 x 200 stick chart as N shards run one after another on
// one thread (each shard's rows start from scratch, as the whole chart's do), against N = 1.
void BM_StickChartShards(benchmark::State& st) {
  ChartSpec s = namedChart(0, 200, 1, ChartMethod::Continuation);
  s.shards = static_cast<int>(st.range(0));
  for (auto _ : st) {
    for (s.shard = 0; s.shard < s.shards; ++s.shard) {
      const ChartResult r = stabilityChart(s);
      benchmark::DoNotOptimize(r.cells.data());
    }
  }
}
BENCHMARK(BM_StickChartShards)->Arg(1)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();

// A delay volume: the 50 x 50 stick chart at 9 delays 0.02..0.1 s, critical delays bisected to
// 1e-4 s, both cores.
void BM_StickVolume(benchmark::State& st) {
  VolumeSpec v;
  v.chart = namedChart(0, 50, 2, ChartMethod::Continuation);
  v.lo = 0.02;
  v.hi = 0.1;
  v.n = 9;
  for (auto _ : st) {
    const VolumeResult r = delayVolume(v);
    benchmark::DoNotOptimize(r.cells.data());
  }
  st.counters["points"] = 50.0 * 50 * 9;
}
BENCHMARK(BM_StickVolume)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

void BM_Fig8Sweep(benchmark::State& st) {
  static const auto wheel = makePlant(PlantKind::ReactionWheel);
  SweepSpec s;
  s.plant = wheel.get();
  s.actuation = Actuation::Effort;
  s.fixed = makeGains(*wheel, Actuation::Effort, {{"dpsi", 0.2}});
  const int n = static_cast<int>(st.range(0));
  s.x = {gainAxis(*wheel, Actuation::Effort, "pphi"), 0.0, 150.0, n};
  s.y = {gainAxis(*wheel, Actuation::Effort, "dphi"), 0.0, 25.0, n};
  s.run.period = 0.04;
  s.run.delay_steps = 1;
  s.run.quantum = 0.000537;   // N m (0.537 N mm)
  s.run.saturation = 0.0537;  // N m (53.7 N mm)
  s.run.duration = 90.0;
  s.run.initial = State::Zero(wheel->stateSize());
  s.run.initial[wheel->stateIndex("phi")] = 0.01;
  s.threads = 2;
  for (auto _ : st) {
    const SweepResult r = sweep(s);
    benchmark::DoNotOptimize(r.cells.data());
  }
  st.counters["points"] = static_cast<double>(n) * n;
}
BENCHMARK(BM_Fig8Sweep)->Arg(200)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace balance::sim

BENCHMARK_MAIN();
