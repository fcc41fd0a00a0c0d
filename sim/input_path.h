#pragma once
// From the subject's hand to the plant: a normalized input u in [-1, 1] becomes the
// manipulated variable (mv) that drives the plant.
//
//   u --(dead zone, gain)--> mv_cmd --(quantization, saturation)--> (zero-order-hold
//   sampling) --> (motor delay) --> mv applied
//
// Quantization and saturation follow paper 003 eq. 19-20: quantize first (integer part,
// i.e. rounding toward zero), then saturate at +-Q_max. Eq. 19 as printed has a garbled
// second case; the saturated value is Q_max sign(Q_quant) when |Q_quant| >= Q_max. Sampling
// holds the value computed at each sampling instant t_i = i dt_s over [t_i, t_{i+1})
// (paper 003 eq. 4, 15). A subject model (sim/subject_model.h) enters at mv_cmd.

#include <cstdint>
#include <limits>
#include <vector>

#include "sim/servo.h"

namespace balance::sim {

struct InputMapping {
  double gain = 1.0;       // mv units per unit of u: mv_cmd = gain * deadzone(u)
  double dead_zone = 0.0;  // 1, |u| below it reads 0; outside, rescaled to stay continuous
};

// mv_cmd for a device input u (clamped to [-1, 1]).
double mapInput(const InputMapping& m, double u);

struct ActuatorSpec {
  double saturation = std::numeric_limits<double>::infinity();  // mv units, Q_max
  double quantum = 0.0;          // mv units, Q_qs; 0 = no quantization
  double sampling_period = 0.0;  // s, dt_s; 0 = every physics step (a multiple of dt)
  double motor_delay = 0.0;      // s, extra dead time on the mv (a multiple of dt)
  // How the driven coordinate follows the applied mv under angle and velocity control
  // (sim/servo.h): the hand's servo by default, or the papers' ideal schemes.
  ServoSpec servo;
};

// Quantization (paper 003 eq. 20) then saturation (eq. 19, corrected).
double quantizeSaturate(const ActuatorSpec& a, double mv);

class ActuatorPath {
 public:
  // Throws SpecError if the sampling period or motor delay is not a whole number of steps.
  ActuatorPath(const ActuatorSpec& spec, double dt);

  void reset();
  // The mv applied during physics step `step` given the commanded mv at that step.
  double apply(std::int64_t step, double mv_cmd);

  int samplingSteps() const { return sampling_steps_; }
  int motorDelaySteps() const { return delay_steps_; }

 private:
  ActuatorSpec spec_;
  int sampling_steps_;
  int delay_steps_;
  double held_ = 0.0;
  std::vector<double> ring_;  // motor delay line; mv = 0 before the trial starts
};

}  // namespace balance::sim
