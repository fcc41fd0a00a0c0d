#pragma once
// Frame timing: present-to-present intervals, dropped frames (an interval over
// kDroppedFactor frame periods), and the loop's CPU time per frame; summaries for the
// console, the session log and `balancelab window --bench`.

#include <cstdint>
#include <vector>

namespace balance::lab {

inline constexpr double kDroppedFactor = 1.5;  // an interval > 1.5 periods is a dropped frame

struct FrameTiming {
  std::int64_t index = 0;
  double interval_s = 0;  // since the previous frame's presentation (0 for the first)
  bool dropped = false;
};

struct Distribution {
  double mean = 0, p50 = 0, p95 = 0, p99 = 0, max = 0, min = 0;
};

struct FrameSummary {
  std::int64_t frames = 0;
  std::int64_t dropped = 0;
  double period_s = 0;
  Distribution interval_ms;
  Distribution cpu_ms;       // the loop's thread, the whole frame's work
  Distribution core_cpu_ms;  // of which input + physics + draw list (before any GL call)
};

class FrameStats {
 public:
  explicit FrameStats(double period_s);

  // One presented frame: its presentation time (ns), the loop's CPU time for it (ns), and
  // the part of it spent before rendering (input, physics, draw list; ns).
  FrameTiming add(std::int64_t present_ns, std::int64_t cpu_ns, std::int64_t core_cpu_ns = 0);

  std::int64_t frames() const { return frames_; }
  std::int64_t dropped() const { return dropped_; }
  double lastIntervalS() const { return intervals_.empty() ? 0.0 : intervals_.back() * 1e-3; }
  const std::vector<float>& intervalsMs() const { return intervals_; }
  const std::vector<float>& cpuMs() const { return cpu_; }
  FrameSummary summary() const;

 private:
  double period_s_;
  std::int64_t frames_ = 0;
  std::int64_t dropped_ = 0;
  std::int64_t last_present_ = 0;
  std::vector<float> intervals_;  // ms
  std::vector<float> cpu_;        // ms
  std::vector<float> core_cpu_;   // ms
};

Distribution distribution(std::vector<float> values);

}  // namespace balance::lab
