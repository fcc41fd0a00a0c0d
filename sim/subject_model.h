#pragma once
// The model subject: a delayed PD law (sim/gains.h) with a reaction delay, an optional
// perception threshold and optional motor noise. It plays the subject in scripted runs and
// is the controller the stability analysis analyses.
//
// What it perceives is the displayed state (already delayed by the visual delay), delayed
// once more by its own reaction delay with a discrete or gamma kernel (sim/delay_kernel.h).
// Below a perception threshold a perceived component reads zero (paper 001 sec. 6: the
// mechanism of micro-chaos). Motor noise is Gaussian, added to the commanded mv; the
// generator is seeded (sim/rng.h). It is either white, drawn every noise_period, or, with
// noise_tau > 0, coloured. The white draws are, by default (noise_interpolation = Linear),
// joined by straight lines: e(t) runs linearly from the draw at t_i = i noise_period to the
// next one, so it is continuous under every scheme (issue 18: held noise jumped every
// period, and under angle control each jump flung the see-saw). Its variance is
// motor_noise^2 ((1 - s)^2 + s^2) at the fraction s of a period: motor_noise^2 at the draws,
// half of it at mid-period, 2/3 of it on average. The draws are the held noise's deviates,
// one period ahead (two at t = 0). Hold keeps the held noise (records before issue 18 replay
// with it). Linear rather than coloured noise by default: it keeps noise_period's meaning and
// every protocol's noise level, and needs no new time constant. The coloured noise: an
// Ornstein-Uhlenbeck process (first-order low-pass of white noise) with time constant noise_tau and
// stationary standard deviation motor_noise, stepped exactly every physics step,
//   e_{k+1} = a e_k + motor_noise sqrt(1 - a^2) w_k,   a = exp(-dt / noise_tau),
// e_0 drawn from the stationary law: continuous, no jumps, stationary from t = 0 (real
// subjects' motor noise is coloured; it is what makes closed-loop identification hard,
// sim/analysis/identify.h). An optional first-order output lag (a neuromuscular time constant
// output_lag) filters the commanded mv, noise included:
//   z_k = c z_{k-1} + (1 - c) u_k,   c = exp(-dt / output_lag),   z_0 = u_0,
// the exact response of the lag to u held over (t_{k-1}, t_k].

#include <array>
#include <cstdint>

#include "sim/delay_kernel.h"
#include "sim/delay_line.h"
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
  double noise_period = 0.01;  // s, white noise drawn every period (a multiple of dt); not
                               // used when noise_tau > 0
  Interpolation noise_interpolation = Interpolation::Linear;  // between the draws
  double noise_tau = 0.0;   // s, time constant of coloured (OU) noise; 0 = white and held
  double output_lag = 0.0;  // s, first-order lag on the commanded mv; 0 = none
  std::uint64_t seed = 1;   // seeds the motor noise
};

// The PD law applied to a perceived state, after the perception threshold.
double pdLaw(const SubjectModelSpec& m, const State& perceived, int dof);

// The coloured noise and the output lag above, stepped once per physics step.
class MotorPath {
 public:
  // Throws SpecError for a negative or non-finite noise_tau or output_lag.
  MotorPath(const SubjectModelSpec& m, double dt);
  // e_k for the noise, given a standard normal deviate w for this step.
  double colouredNoise(double w);
  // z_k for the commanded u_k.
  double lag(double u);

 private:
  double sd_;
  double a_ = 0.0, b_ = 0.0;  // noise: e_{k+1} = a e_k + b w
  double c_ = 0.0;            // lag: z_k = c z_{k-1} + (1 - c) u_k
  double e_ = 0.0, z_ = 0.0;
  bool started_noise_ = false, started_lag_ = false;
};

}  // namespace balance::sim
