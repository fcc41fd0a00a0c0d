#pragma once
// The mouse as the subject's input: the horizontal position mapped linearly to [-1, 1] over
// a span of the window (absolute), or horizontal motion accumulated (relative: the pointer
// is captured with SDL's relative mode, so the screen's edge does not stop it).
//
//   absolute: u = (x - centre) / (span / 2), clamped;   relative: u += dx / (span / 2), clamped.
// span and centre are in window pixels; centre < 0 means the window's middle.

#include "ui/input/input_device.h"

namespace balance::ui {

struct MouseConfig {
  enum class Mode { Absolute, Relative };
  Mode mode = Mode::Absolute;
  double span_px = 800.0;  // px of travel from u = -1 to u = +1
  double centre_px = -1;   // px, where u = 0 (absolute mode); < 0: window centre
  bool invert = false;
};

class MouseInput final : public SystemInputDevice {
 public:
  explicit MouseInput(MouseConfig config) : SystemInputDevice("mouse"), config_(config) {}

  void handle(const SDL_Event& e, std::int64_t t_ns, InputTimeline& out,
              std::vector<DeviceEvent>& events) override;

  // The window's width (px), for the default centre.
  void setWindowWidth(int w) { window_width_ = w; }
  const MouseConfig& config() const { return config_; }

 private:
  MouseConfig config_;
  int window_width_ = 0;
};

}  // namespace balance::ui
