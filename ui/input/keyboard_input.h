#pragma once
// The keyboard as the subject's input, for tests and pilots: holding Left (or A) gives
// -level, Right (or D) +level, both or neither 0. Key repeats are ignored.

#include "ui/input/input_device.h"

namespace balance::ui {

class KeyboardInput final : public SystemInputDevice {
 public:
  explicit KeyboardInput(double level = 1.0) : SystemInputDevice("keyboard"), level_(level) {}

  void handle(const SDL_Event& e, std::int64_t t_ns, InputTimeline& out,
              std::vector<DeviceEvent>& events) override;

 private:
  double level_;
  bool left_ = false, right_ = false;
};

}  // namespace balance::ui
