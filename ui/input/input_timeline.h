#pragma once
// The subject's input as a step function of wall time: each device event sets the value
// from its timestamp on. The input of a physics step is the value at the step's start time,
// i.e. the latest event not later than that step.

#include <cstdint>
#include <deque>

namespace balance::ui {

struct InputSample {
  std::int64_t t_ns = 0;  // steady_clock time of the event
  double u = 0;           // normalized input in [-1, 1]
};

class InputTimeline {
 public:
  explicit InputTimeline(double initial = 0.0) : initial_(initial) {}

  // Appends an event. Events out of time order (a device with an older stamp than the last)
  // are moved to the last stamp: the timeline never rewrites the past.
  void push(std::int64_t t_ns, double u);
  // The latest value whose time is <= t_ns (the initial value before the first event).
  double valueAt(std::int64_t t_ns) const;
  // Forgets events no longer needed to answer valueAt(t) for t >= t_ns.
  void prune(std::int64_t t_ns);

  double latest() const { return samples_.empty() ? initial_ : samples_.back().u; }
  const std::deque<InputSample>& samples() const { return samples_; }
  std::size_t size() const { return samples_.size(); }

 private:
  double initial_;
  std::deque<InputSample> samples_;
};

}  // namespace balance::ui
