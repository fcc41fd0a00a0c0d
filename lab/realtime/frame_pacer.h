#pragma once
// Frame pacing where the display gives no vsync (Xvfb; TOOLCHAIN.md): frames are released
// on an absolute schedule, deadline_{n+1} = deadline_n + period, so waits do not drift.
// After a stall of more than kPacerResyncPeriods periods the schedule restarts from now
// instead of releasing a burst of late frames.

#include <cstdint>

namespace balance::lab {

inline constexpr double kPacerResyncPeriods = 2.0;  // periods late before the schedule restarts

class FramePacer {
 public:
  explicit FramePacer(std::int64_t period_ns);

  // The time to wait for before the next frame's work, given the time now. The first call
  // starts the schedule (returns now).
  std::int64_t nextDeadline(std::int64_t now_ns);
  std::int64_t period() const { return period_ns_; }
  int restarts() const { return restarts_; }

 private:
  std::int64_t period_ns_;
  std::int64_t deadline_ = 0;
  bool started_ = false;
  int restarts_ = 0;
};

}  // namespace balance::lab
