#pragma once
// Simulation sweeps for what linear theory cannot answer (paper 003 sec. 4, Fig. 8-9):
// digital control with the torque quantized and saturated at the sampling instants
// (paper 003 eq. 19-21; sim/input_path.h), simulated at every point of a gain grid and
// classified.
//
// Between samples the plant is linear under a constant input, so it is stepped with its exact
// discrete map (sim/analysis/sampled_map.h: x_{i+1} = Phi x_i + Gamma v_i [+ Phi J dv]), one
// matrix-vector product per sampling period instead of 40 RK4 steps, exact for the linearized
// plant. The nonlinear simulator (sim/simulation.h) runs the same loop with sin(phi); the
// README compares the two on a few points.
//
// Classes (the failure predicate is the plant's, e.g. |phi| > 20 deg for the reaction wheel,
// checked at the sampling instants):
//   rest:      survives, and over the last tenth of the run every fed-back signal (a
//              coordinate with a P gain, a velocity with a D gain, SI units) stays below
//              rest_fraction of the largest initial one;
//   bounded:   survives, but keeps moving (micro-chaos of the quantizer, or a
//              saturation-bounded oscillation);
//   transient: falls, after transient_after seconds and later than the linear loop explains:
//              the same gains without quantization and saturation either do not fall or fall
//              in less than half the time ("transient stabilization", Fig. 9: the nonlinearity
//              holds the pendulum up for a while);
//   falls:     falls as the linear instability predicts (or within transient_after).
// A slow linear divergence that takes longer than transient_after is thus not mistaken for
// transient stabilization.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "sim/analysis/stability_chart.h"
#include "sim/analysis/state_space.h"
#include "sim/types.h"

namespace balance::sim {

enum class SweepClass { Rest, Bounded, Transient, Falls };
std::string sweepClassName(SweepClass c);

struct SampledRunSpec {
  double period = 0.04;  // s
  int delay_steps = 1;
  double quantum = 0.0;                                         // mv units (Q_qs), 0 = none
  double saturation = std::numeric_limits<double>::infinity();  // mv units (Q_max)
  double duration = 90.0;                                       // s
  double transient_after = 10.0;                                // s
  double rest_fraction = 1e-3;
  State initial;  // plant state at t = 0 (and before)
};

struct SampledRun {
  bool fell = false;
  double fall_time = std::numeric_limits<double>::quiet_NaN();         // s
  double linear_fall_time = std::numeric_limits<double>::quiet_NaN();  // s, without Q_qs, Q_max
  double final_amplitude = 0.0;  // max over the last tenth of |fed-back signals|
  SweepClass cls = SweepClass::Rest;
};

// One run of the linear plant under the quantized, saturated, sampled PD law.
SampledRun runSampled(const Plant& plant, Actuation a, const Gains& g, const SampledRunSpec& s);

struct SweepSpec {
  const Plant* plant = nullptr;
  Actuation actuation = Actuation::Effort;
  Gains fixed;
  ChartAxis x, y;
  SampledRunSpec run;
  int threads = 1;
  // Only rows j with j % shards == shard are simulated (the others keep x, y only): shard
  // `shard` of `shards` (app: --shard K/N). A point's result depends only on its gains.
  int shard = 0, shards = 1;
};

struct SweepCell {
  double x = 0.0, y = 0.0;  // axis units
  SweepClass cls = SweepClass::Rest;
  double fall_time = std::numeric_limits<double>::quiet_NaN();
  double linear_fall_time = std::numeric_limits<double>::quiet_NaN();
  double final_amplitude = 0.0;
  double radius = 0.0;  // the linear (unquantized, unsaturated) map's spectral radius
};

struct SweepResult {
  std::vector<SweepCell> cells;  // row-major: y outer, x inner
  int x_n = 0, y_n = 0;
  const SweepCell& at(int i, int j) const { return cells[static_cast<std::size_t>(j) * x_n + i]; }
};

SweepResult sweep(const SweepSpec& s);

}  // namespace balance::sim
