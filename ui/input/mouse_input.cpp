#include "ui/input/mouse_input.h"

#include <algorithm>

namespace balance::ui {

void MouseInput::handle(const SDL_Event& e, std::int64_t t_ns, InputTimeline& out,
                        std::vector<DeviceEvent>& /*events*/) {
  if (e.type != SDL_MOUSEMOTION) return;
  const double half = 0.5 * config_.span_px;
  if (half <= 0) return;
  double v = 0;
  if (config_.mode == MouseConfig::Mode::Absolute) {
    const double centre = config_.centre_px >= 0 ? config_.centre_px : 0.5 * window_width_;
    v = (e.motion.x - centre) / half;
  } else {
    v = (config_.invert ? -value_ : value_) + e.motion.xrel / half;
  }
  v = std::clamp(v, -1.0, 1.0);
  value_ = config_.invert ? -v : v;
  out.push(t_ns, value_);
}

}  // namespace balance::ui
