#include "sim/subject_model.h"

#include <cmath>
#include <string>

#include "sim/spec_error.h"

namespace balance::sim {

double pdLaw(const SubjectModelSpec& m, const State& y, int dof) {
  double mv = 0.0;
  for (int i = 0; i < dof; ++i) {
    const double qi = std::abs(y[i]) < m.threshold[i] ? 0.0 : y[i];
    const double vi = std::abs(y[dof + i]) < m.threshold[dof + i] ? 0.0 : y[dof + i];
    mv += m.gains.P[i] * qi + m.gains.D[i] * vi;
  }
  return mv;
}

MotorPath::MotorPath(const SubjectModelSpec& m, double dt) : sd_(m.motor_noise) {
  if (!std::isfinite(m.noise_tau) || m.noise_tau < 0.0) {
    throw SpecError("noise time constant must be a finite number >= 0 s");
  }
  if (!std::isfinite(m.output_lag) || m.output_lag < 0.0) {
    throw SpecError("output lag must be a finite number >= 0 s");
  }
  if (m.noise_tau > 0.0) {
    a_ = std::exp(-dt / m.noise_tau);
    b_ =
        sd_ * std::sqrt(-std::expm1(-2.0 * dt / m.noise_tau));  // sd sqrt(1 - a^2), no cancellation
  }
  if (m.output_lag > 0.0) c_ = std::exp(-dt / m.output_lag);
}

double MotorPath::colouredNoise(double w) {
  e_ = started_noise_ ? a_ * e_ + b_ * w : sd_ * w;
  started_noise_ = true;
  return e_;
}

double MotorPath::lag(double u) {
  z_ = started_lag_ ? c_ * z_ + (1.0 - c_) * u : u;
  started_lag_ = true;
  return z_;
}

}  // namespace balance::sim
