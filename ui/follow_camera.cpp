#include "ui/follow_camera.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace balance::ui {

namespace {
// A time within this many steps of a step's time is that step's (as sim::DelayLine snaps).
constexpr double kStepSnap = 1e-9;
// Samples kept beyond the visual delay: a frame reads at most one step behind the newest
// sample in the frame renderer, and a frame period behind in the real-time loops.
constexpr double kKeptSeconds = 1.0;
}  // namespace

FollowerState followStep(const FollowerState& s, double w, double h, double x0, double slope) {
  if (h <= 0.0) return s;
  if (w == 0.0) return {s.a + s.v * h, s.v};
  // d = a - a_p, a_p(t) = x0 + slope t - 2 slope / w; d'' + 2 w d' + w^2 d = 0.
  const double lag = 2.0 * slope / w;
  const double d0 = s.a - x0 + lag;
  const double dv0 = s.v - slope;
  const double k = dv0 + w * d0;
  const double e = std::exp(-w * h);
  return {x0 + slope * h - lag + (d0 + k * h) * e, slope + (dv0 - w * k * h) * e};
}

FollowCamera::FollowCamera(const sim::Simulation& s, double rate)
    : rate_(rate),
      dt_(s.dt()),
      delay_(s.spec().visual_delay),
      interp_(s.spec().visual_interpolation),
      x0_(s.spec().initial.size() > 0 ? s.spec().initial[0] : 0.0),
      ring_(static_cast<std::size_t>(std::ceil((delay_ + kKeptSeconds) / dt_)) + 3) {
  if (!(rate >= 0.0)) throw std::logic_error("FollowCamera: the rate must be >= 0 rad/s");
}

const FollowCamera::Sample& FollowCamera::sample(std::int64_t j) const {
  return ring_[static_cast<std::size_t>(j % static_cast<std::int64_t>(ring_.size()))];
}

double FollowCamera::slope(const Sample& from, const Sample& to) const {
  return interp_ == sim::Interpolation::Linear ? (to.x - from.x) / dt_ : 0.0;
}

void FollowCamera::readUpTo(const sim::Simulation& s, std::int64_t newest) {
  if (newest < newest_) {
    throw std::logic_error("FollowCamera: the simulation is at step " + std::to_string(newest) +
                           ", before the camera's step " + std::to_string(newest_) +
                           ": a new trial needs a new camera");
  }
  if (static_cast<double>(newest - newest_) * dt_ > kMaxReadGapSeconds + dt_) {
    throw std::logic_error("FollowCamera: " + std::to_string(newest - newest_) +
                           " steps since the last read, more than the simulation's history is "
                           "sure to hold: ask for the aim every frame");
  }
  const auto n = static_cast<std::int64_t>(ring_.size());
  for (std::int64_t j = newest_ + 1; j <= newest; ++j) {
    Sample next;
    // The stored sample of step j: the history at j dt, i.e. displayed at j dt + delay.
    next.x = s.shownAt(static_cast<double>(j) * dt_ + delay_).state[0];
    if (j == 0) {
      next.aim = {x0_, 0.0};  // at rest at the initial position
    } else {
      const Sample& prev = sample(j - 1);
      next.aim = followStep(prev.aim, rate_, dt_, prev.x, slope(prev, next));
    }
    ring_[static_cast<std::size_t>(j % n)] = next;
  }
  newest_ = newest;
}

void FollowCamera::follow(const sim::Simulation& s) {
  if (s.dt() != dt_ || s.spec().visual_delay != delay_) {
    throw std::logic_error("FollowCamera: asked for another trial's aim (dt or delay differ)");
  }
  if (rate_ != 0.0) readUpTo(s, s.stepIndex());
}

CameraAim FollowCamera::aimAt(const sim::Simulation& s, double t) {
  follow(s);
  if (rate_ == 0.0) return {x0_};
  const double u = t - delay_;  // the plant time the frame shows
  if (u <= 0.0) return {x0_};
  const auto k = static_cast<std::int64_t>(std::floor(u / dt_ + kStepSnap));
  double h = u - static_cast<double>(k) * dt_;
  if (h < kStepSnap * dt_) h = 0.0;
  if (k > newest_ || (k == newest_ && h > 0.0)) {
    throw std::logic_error("FollowCamera: display time " + std::to_string(t) +
                           " s is after the history (no state from the future)");
  }
  if (k < newest_ - static_cast<std::int64_t>(ring_.size()) + 1) {
    throw std::logic_error("FollowCamera: display time " + std::to_string(t) +
                           " s is older than the camera keeps");
  }
  const Sample& at = sample(k);
  if (h == 0.0) return {at.aim.a};
  return {followStep(at.aim, rate_, h, at.x, slope(at, sample(k + 1))).a};
}

}  // namespace balance::ui
