#pragma once
// The keyboard as the subject's input, for tests and pilots: holding Left (or A) gives
// -level, Right (or D) +level, both or neither 0. Key repeats are ignored.

#include "ui/input/input_device.h"

namespace balance::ui {

class KeyboardInput final : public InputDevice {
 public:
  explicit KeyboardInput(double level = 1.0) : level_(level) {}

  std::string_view kind() const override { return "keyboard"; }
  std::string name() const override { return "keyboard"; }
  std::string id() const override { return ""; }
  DeviceState state() const override { return DeviceState::Connected; }
  void handle(const SDL_Event& e, std::int64_t t_ns, InputTimeline& out,
              std::vector<DeviceEvent>& events) override;
  double value() const override { return value_; }

 private:
  double level_;
  bool left_ = false, right_ = false;
  double value_ = 0;
};

}  // namespace balance::ui
