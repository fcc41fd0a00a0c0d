#pragma once
// The software part of the setup's latency, estimated from inside the loop (issue 6:
// "a built-in estimate of the software part (input event -> frame presented) logged per
// session"). For each frame that drained new input events, one sample: the time from the
// oldest of them (its SDL timestamp on the steady clock) to the presentation of that frame,
// the first frame whose physics and picture could reflect it. The oldest event is the one
// that waited longest, so a sample is the frame's worst case; one sample per frame keeps
// a 1 kHz device from outweighing a 125 Hz one.
//
// Excluded, by definition: the imposed visual delay (the protocol's, exact to the
// interpolation), and what happens outside the program before the event is stamped (USB
// polling, the device's own filtering) or after the swap (compositor, scan-out, pixel
// response): a photodiode on the latency-check patch measures those (ui/latency_check.h).

#include <cstdint>
#include <vector>

#include "lab/realtime/frame_stats.h"

namespace balance::lab {

class InputLatency {
 public:
  // An input event drained this frame, stamped event_ns (steady clock).
  void arrived(std::int64_t event_ns);
  // The frame was presented at present_ns: closes the frame's sample, if it had new input.
  void presented(std::int64_t present_ns);

  std::int64_t samples() const { return static_cast<std::int64_t>(ms_.size()); }
  const std::vector<float>& latenciesMs() const { return ms_; }
  Distribution summary() const { return distribution(ms_); }

 private:
  bool pending_ = false;
  std::int64_t oldest_ns_ = 0;
  std::vector<float> ms_;
};

}  // namespace balance::lab
