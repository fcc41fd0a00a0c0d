#include "lab/realtime/frame_pacer.h"

namespace balance::lab {

FramePacer::FramePacer(std::int64_t period_ns) : period_ns_(period_ns > 0 ? period_ns : 1) {}

std::int64_t FramePacer::nextDeadline(std::int64_t now_ns) {
  if (!started_) {
    started_ = true;
    deadline_ = now_ns;
    return deadline_;
  }
  deadline_ += period_ns_;
  if (now_ns - deadline_ > static_cast<std::int64_t>(kPacerResyncPeriods * period_ns_)) {
    deadline_ = now_ns;
    ++restarts_;
  }
  return deadline_;
}

}  // namespace balance::lab
