#include "lab/realtime/step_scheduler.h"

#include <algorithm>
#include <cmath>

namespace balance::lab {

StepScheduler::StepScheduler(double dt)
    : dt_(dt), dt_ns_(std::max<std::int64_t>(1, std::llround(dt * 1e9))) {}

void StepScheduler::start(std::int64_t now_ns) {
  origin_ns_ = now_ns;
  history_.clear();
  history_.push_back({0, now_ns});
  paused_ = false;
  resyncs_ = 0;
  lost_ns_ = 0;
}

int StepScheduler::due(std::int64_t now_ns, std::int64_t steps_done) {
  if (paused_ || now_ns < origin_ns_) return 0;
  // Steps whose end is <= now: 0 .. floor((now - origin) / dt) - 1.
  const std::int64_t target = (now_ns - origin_ns_) / dt_ns_;
  const std::int64_t behind = target - steps_done;
  if (behind <= 0) return 0;
  const auto budget = static_cast<std::int64_t>(std::llround(kMaxCatchUpSeconds / dt_));
  const std::int64_t run = std::min(behind, std::max<std::int64_t>(1, budget));
  const std::int64_t lag_after = (behind - run) * dt_ns_;
  if (lag_after > static_cast<std::int64_t>(kResyncLagSeconds * 1e9)) {
    origin_ns_ += lag_after;
    history_.push_back({steps_done, origin_ns_});
    lost_ns_ += lag_after;
    ++resyncs_;
  }
  return static_cast<int>(run);
}

void StepScheduler::pause(std::int64_t now_ns) {
  if (paused_) return;
  paused_ = true;
  paused_at_ = now_ns;
}

void StepScheduler::resume(std::int64_t now_ns, std::int64_t steps_done) {
  if (!paused_) return;
  paused_ = false;
  origin_ns_ += now_ns - paused_at_;
  history_.push_back({steps_done, origin_ns_});
}

std::int64_t StepScheduler::wallTimeOfStep(std::int64_t k) const {
  std::int64_t origin = origin_ns_;
  for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
    if (k >= it->first_step) {
      origin = it->origin_ns;
      break;
    }
  }
  return origin + k * dt_ns_;
}

double StepScheduler::simTimeAt(std::int64_t now_ns) const {
  const std::int64_t t = (paused_ ? paused_at_ : now_ns) - origin_ns_;
  return static_cast<double>(t) * 1e-9;
}

}  // namespace balance::lab
