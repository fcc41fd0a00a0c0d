#include "sim/input_path.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/spec_error.h"
#include "sim/trial_budget.h"

namespace balance::sim {

namespace {

int wholeSteps(double seconds, double dt, const char* what) {
  if (!std::isfinite(seconds) || seconds < 0.0) {
    throw SpecError(std::string(what) + " must be a finite number >= 0 s");
  }
  const double steps = seconds / dt;
  if (steps > kMaxHistorySteps) {
    throw SpecError(std::string(what) + " = " + std::to_string(seconds) + " s is " +
                    std::to_string(steps) + " physics steps; the limit is " +
                    std::to_string(kMaxHistorySteps));
  }
  const double rounded = std::round(steps);
  if (std::abs(steps - rounded) > 1e-6) {
    throw SpecError(std::string(what) + " = " + std::to_string(seconds) +
                    " s is not a whole number of physics steps of " + std::to_string(dt) +
                    " s; choose a multiple of the step");
  }
  return static_cast<int>(rounded);
}

}  // namespace

double mapInput(const InputMapping& m, double u) {
  u = std::clamp(u, -1.0, 1.0);
  const double a = std::abs(u);
  if (a <= m.dead_zone) return 0.0;
  const double shaped = (a - m.dead_zone) / (1.0 - m.dead_zone);
  return m.gain * std::copysign(shaped, u);
}

double quantizeSaturate(const ActuatorSpec& a, double mv) {
  if (a.quantum > 0.0) mv = a.quantum * std::trunc(mv / a.quantum);
  if (std::abs(mv) >= a.saturation) mv = std::copysign(a.saturation, mv);
  return mv;
}

ActuatorPath::ActuatorPath(const ActuatorSpec& spec, double dt)
    : spec_(spec),
      sampling_steps_(std::max(1, wholeSteps(spec.sampling_period, dt, "sampling period"))),
      delay_steps_(wholeSteps(spec.motor_delay, dt, "motor delay")),
      ring_(static_cast<std::size_t>(delay_steps_) + 1, 0.0) {
  if (!(spec.saturation > 0.0)) throw SpecError("saturation must be > 0 (mv units)");
  if (!(spec.quantum >= 0.0) || !std::isfinite(spec.quantum)) {
    throw SpecError("quantum must be a finite number >= 0 (mv units)");
  }
}

void ActuatorPath::reset() {
  held_ = 0.0;
  std::fill(ring_.begin(), ring_.end(), 0.0);
}

double ActuatorPath::apply(std::int64_t step, double mv_cmd) {
  if (step % sampling_steps_ == 0) held_ = quantizeSaturate(spec_, mv_cmd);
  if (delay_steps_ == 0) return held_;
  const std::size_t n = ring_.size();
  ring_[static_cast<std::size_t>(step) % n] = held_;
  // The value pushed delay_steps_ steps ago (zero before the trial started).
  const std::int64_t k = step - delay_steps_;
  return k < 0 ? 0.0 : ring_[static_cast<std::size_t>(k) % n];
}

}  // namespace balance::sim
