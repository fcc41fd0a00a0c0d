#include "ui/latency_check.h"

#include <algorithm>

#include "ui/color.h"

namespace balance::ui {

void LatencyCheck::update(const InputTimeline& input) {
  bool state = on_;
  std::int64_t changed_at = 0;
  bool changed = false;
  for (const InputSample& s : input.samples()) {
    if (s.t_ns <= scanned_to_) continue;
    const bool above = s.u > threshold_;
    if (above != state) {
      state = above;
      changed_at = s.t_ns;
      changed = true;
    }
    scanned_to_ = s.t_ns;
  }
  // Only a net change shows on screen: a crossing and back within one frame is invisible.
  if (changed && state != on_) {
    on_ = state;
    pending_ = true;
    crossed_at_ = changed_at;
  }
}

double LatencyCheck::patchSizePx(const View& view) {
  return std::max(40.0, view.height_px / 8.0);
}

void LatencyCheck::draw(const View& view, DrawList& out) const {
  const double s = patchSizePx(view);
  const double h = view.height_px;
  out.add("latency_patch", Space::Screen,
          Polygon{{{0, h - s}, {s, h - s}, {s, h}, {0, h}},
                  on_ ? palette::kFlashOn : palette::kFlashOff});
}

void LatencyCheck::presented(std::int64_t present_ns) {
  if (!pending_) return;
  pending_ = false;
  latencies_ms_.push_back(static_cast<float>(static_cast<double>(present_ns - crossed_at_) * 1e-6));
}

}  // namespace balance::ui
