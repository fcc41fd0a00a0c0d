#include "lab/realtime/input_latency.h"

#include <algorithm>

namespace balance::lab {

void InputLatency::arrived(std::int64_t event_ns) {
  oldest_ns_ = pending_ ? std::min(oldest_ns_, event_ns) : event_ns;
  pending_ = true;
}

void InputLatency::presented(std::int64_t present_ns) {
  if (!pending_) return;
  pending_ = false;
  ms_.push_back(static_cast<float>(static_cast<double>(present_ns - oldest_ns_) * 1e-6));
}

}  // namespace balance::lab
