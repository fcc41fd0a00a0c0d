#include "ui/input/input_timeline.h"

#include <algorithm>

namespace balance::ui {

void InputTimeline::push(std::int64_t t_ns, double u) {
  if (!samples_.empty() && t_ns < samples_.back().t_ns) t_ns = samples_.back().t_ns;
  samples_.push_back({t_ns, u});
}

double InputTimeline::valueAt(std::int64_t t_ns) const {
  // First sample later than t; the one before it is the latest not later than t.
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), t_ns,
                                   [](std::int64_t t, const InputSample& s) { return t < s.t_ns; });
  return it == samples_.begin() ? initial_ : std::prev(it)->u;
}

void InputTimeline::prune(std::int64_t t_ns) {
  // Keep the latest sample <= t_ns (it answers valueAt(t_ns)); drop everything before it.
  while (samples_.size() >= 2 && samples_[1].t_ns <= t_ns) {
    initial_ = samples_.front().u;
    samples_.pop_front();
  }
}

}  // namespace balance::ui
