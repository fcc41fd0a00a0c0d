#include "sim/delay_line.h"

#include <algorithm>
#include <cmath>

namespace balance::sim {

namespace {
// A delay within this many steps of an integer is that integer: t - tau computed in floating
// point must still land on a stored sample when tau is a whole number of steps.
constexpr double kStepSnap = 1e-9;
}  // namespace

DelayLine::DelayLine(int width, int capacity)
    : width_(width),
      capacity_(std::max(capacity, 2)),
      ring_(static_cast<std::size_t>(capacity_) * width, 0.0),
      initial_(width, 0.0) {}

void DelayLine::reset(const State& initial) {
  for (int i = 0; i < width_; ++i) initial_[i] = initial[i];
  newest_ = -1;
}

void DelayLine::push(const State& s) {
  ++newest_;
  double* slot = &ring_[static_cast<std::size_t>(newest_ % capacity_) * width_];
  for (int i = 0; i < width_; ++i) slot[i] = s[i];
}

const double* DelayLine::sample(std::int64_t m) const {
  const std::int64_t k = newest_ - m;  // step index wanted
  if (k < 0 || newest_ < 0) return initial_.data();
  // Older than what is kept: the oldest sample kept (callers size capacity so this never
  // happens on the simulation path).
  const std::int64_t oldest = std::max<std::int64_t>(0, newest_ - capacity_ + 1);
  const std::int64_t kk = std::max(k, oldest);
  return &ring_[static_cast<std::size_t>(kk % capacity_) * width_];
}

State DelayLine::readStepsAgo(double steps, Interpolation interp) const {
  State out(width_);
  steps = std::max(steps, 0.0);
  double whole = std::floor(steps + kStepSnap);
  double frac = steps - whole;
  if (frac < kStepSnap) frac = 0.0;
  const auto m = static_cast<std::int64_t>(whole);
  if (frac == 0.0) {
    const double* a = sample(m);
    for (int i = 0; i < width_; ++i) out[i] = a[i];
    return out;
  }
  if (interp == Interpolation::Hold) {
    const double* a = sample(m + 1);  // latest sample not later than t - tau
    for (int i = 0; i < width_; ++i) out[i] = a[i];
    return out;
  }
  const double* a = sample(m);      // later sample (time t_newest - m dt)
  const double* b = sample(m + 1);  // earlier sample
  for (int i = 0; i < width_; ++i) out[i] = (1.0 - frac) * a[i] + frac * b[i];
  return out;
}

State DelayLine::readAt(double t, double dt, Interpolation interp) const {
  const double newest_t = static_cast<double>(newest_) * dt;
  return readStepsAgo((newest_t - t) / dt, interp);
}

}  // namespace balance::sim
