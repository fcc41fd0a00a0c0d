// One physics step (RK4 with the model subject reading the delay history) per plant, and a
// baseline in the same process: a plain delay-line read, to quote steps as ratios on a
// shared, noisy machine. Run: build/<dir>/tests/bench/sim_step_bench

#include <benchmark/benchmark.h>

#include "sim/plant_registry.h"
#include "sim/simulation.h"

namespace balance::sim {
namespace {

void BM_BaselineDelayRead(benchmark::State& st) {
  DelayLine d(6, 256);
  State s = State::Zero(6);
  d.reset(s);
  for (int k = 0; k < 200; ++k) d.push(s);
  double acc = 0;
  for (auto _ : st) {
    acc += d.readStepsAgo(80.5, Interpolation::Linear)[0];
    benchmark::DoNotOptimize(acc);
  }
}
BENCHMARK(BM_BaselineDelayRead);

void stepBench(benchmark::State& st, PlantKind kind, Actuation a, DelayKernel kernel) {
  SimulationSpec spec;
  spec.actuation = a;
  spec.visual_delay = 0.04;
  SubjectModelSpec m;
  m.reaction_delay = 0.08;
  m.kernel = kernel;
  m.gains.P[0] = 1e-3;  // tiny gains: the state stays finite for as long as the loop runs
  spec.model = m;
  const auto plant = makePlant(kind);
  spec.initial = State::Zero(plant->stateSize());
  spec.initial[0] = 1e-6;
  Simulation s(plant, spec);
  for (auto _ : st) {
    const StepRecord& r = s.stepModel();
    benchmark::DoNotOptimize(r.state.data());
    // The failure predicate is evaluated every step; a failed plant keeps integrating.
  }
}

void BM_StepBallBeamTorque(benchmark::State& st) {
  stepBench(st, PlantKind::BallBeam, Actuation::Effort, {});
}
void BM_StepBallBeamAngle(benchmark::State& st) {
  stepBench(st, PlantKind::BallBeam, Actuation::Position, {});
}
void BM_StepPendulumCartBeamTorque(benchmark::State& st) {
  stepBench(st, PlantKind::PendulumCartBeam, Actuation::Effort, {});
}
void BM_StepStickCartForce(benchmark::State& st) {
  stepBench(st, PlantKind::StickCart, Actuation::Effort, {});
}
void BM_StepStickCartForceGamma2(benchmark::State& st) {
  stepBench(st, PlantKind::StickCart, Actuation::Effort, {DelayKernel::Kind::Gamma, 2});
}
void BM_StepReactionWheelTorque(benchmark::State& st) {
  stepBench(st, PlantKind::ReactionWheel, Actuation::Effort, {});
}
BENCHMARK(BM_StepBallBeamTorque);
BENCHMARK(BM_StepBallBeamAngle);
BENCHMARK(BM_StepPendulumCartBeamTorque);
BENCHMARK(BM_StepStickCartForce);
BENCHMARK(BM_StepStickCartForceGamma2);
BENCHMARK(BM_StepReactionWheelTorque);

}  // namespace
}  // namespace balance::sim

BENCHMARK_MAIN();
