#pragma once
// The model subject: a delayed PD law (sim/gains.h) with a reaction delay, an optional
// perception threshold and optional motor noise. It plays the subject in scripted runs and
// is the controller the stability analysis analyses.
//
// What it perceives is the displayed state (already delayed by the visual delay), delayed
// once more by its own reaction delay with a discrete or gamma kernel (sim/delay_kernel.h).
// Below a perception threshold a perceived component reads zero (paper 001 sec. 6: the
// mechanism of micro-chaos). Motor noise is Gaussian, added to the commanded mv, redrawn
// every noise_period and held in between; the generator is seeded (sim/rng.h).

#include <array>
#include <cstdint>

#include "sim/delay_kernel.h"
#include "sim/gains.h"
#include "sim/rng.h"
#include "sim/types.h"

namespace balance::sim {

struct SubjectModelSpec {
  Gains gains;                // physical units (sim/gains.h)
  double reaction_delay = 0;  // s, the kernel's tau (discrete delay, or the gamma mode)
  DelayKernel kernel;         // discrete or gamma:n
  std::array<double, kMaxState> threshold{};  // per state component, state units; 0 = none
  double motor_noise = 0;                     // mv units, standard deviation of the motor noise
  double noise_period = 0.01;                 // s, noise redrawn every period (a multiple of dt)
  std::uint64_t seed = 1;                     // seeds the motor noise
};

// The PD law applied to a perceived state, after the perception threshold.
double pdLaw(const SubjectModelSpec& m, const State& perceived, int dof);

}  // namespace balance::sim
