#pragma once
// The latency-check mode: a patch in a screen corner, white while the subject's input is
// above a threshold and black otherwise, NOT delayed (it shows the input as the program
// knows it), for measuring the setup's intrinsic latency with a photodiode or a high-speed
// camera (input crossing -> light).
//
// The program also estimates the software part itself: for each crossing, the time from the
// input event that crossed (its SDL timestamp on the steady clock) to the presentation of
// the first frame whose patch showed it. What it cannot see (USB polling, the display's
// scan-out and pixel response) is what the photodiode adds.

#include <cstdint>
#include <vector>

#include "ui/draw_list.h"
#include "ui/input/input_timeline.h"
#include "ui/view.h"

namespace balance::ui {

class LatencyCheck {
 public:
  explicit LatencyCheck(double threshold) : threshold_(threshold) {}

  // At the start of a frame's drawing: reads the input events that arrived since the last
  // frame and decides the patch's state.
  void update(const InputTimeline& input);
  // Before the first frame: the input so far sets the patch's initial state, which is not a
  // crossing (a stick already above the threshold when the device opened).
  void prime(const InputTimeline& input) {
    update(input);
    pending_ = false;
  }
  // Adds the patch (bottom-left corner, screen space, tag "latency_patch").
  void draw(const View& view, DrawList& out) const;
  // After the frame was presented at present_ns: completes the pending crossing, if any.
  void presented(std::int64_t present_ns);

  bool on() const { return on_; }
  double threshold() const { return threshold_; }
  // Event-to-present latencies of the crossings so far (ms).
  const std::vector<float>& latenciesMs() const { return latencies_ms_; }

  static double patchSizePx(const View& view);

 private:
  double threshold_;
  bool on_ = false;
  std::int64_t scanned_to_ = INT64_MIN;  // events up to this time have been read
  bool pending_ = false;
  std::int64_t crossed_at_ = 0;
  std::vector<float> latencies_ms_;
};

}  // namespace balance::ui
