#pragma once
// A joystick or gamepad through SDL's GameController API: one axis (by SDL's name: leftx,
// lefty, rightx, righty, lefttrigger, righttrigger), calibrated (ui/input/axis_calibration.h),
// and every button's presses (takePresses: SDL's controller buttons, a = 0, b = 1, ...; a
// joystick's buttons 0, 1, ... in the order of its mapping, as for SDL's virtual controller).
//
// The first controller that appears is used (or the one whose GUID was asked for). When it
// is unplugged the device reports device_lost; when a controller with the same GUID returns
// it is reopened and reports device_back, and its current position becomes the input.
// SDL must be initialised with SDL_INIT_GAMECONTROLLER; set
// SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS=1 (TOOLCHAIN.md), or events stop without focus.

#include <string>

#include "ui/input/axis_calibration.h"
#include "ui/input/input_device.h"

namespace balance::ui {

struct GamepadConfig {
  std::string axis = "leftx";
  AxisCalibration calibration;
  std::string guid;  // empty: the first controller
};

class GamepadInput final : public InputDevice {
 public:
  // Throws std::runtime_error for an axis name SDL does not know.
  explicit GamepadInput(GamepadConfig config);
  ~GamepadInput() override;
  GamepadInput(const GamepadInput&) = delete;
  GamepadInput& operator=(const GamepadInput&) = delete;

  std::string_view kind() const override { return "joystick"; }
  std::string name() const override { return name_; }
  std::string id() const override { return guid_; }
  DeviceState state() const override { return state_; }
  void handle(const SDL_Event& e, std::int64_t t_ns, InputTimeline& out,
              std::vector<DeviceEvent>& events) override;
  double value() const override { return value_; }
  void takePresses(std::vector<ButtonPress>& out) override;

  const GamepadConfig& config() const { return config_; }
  void setCalibration(const AxisCalibration& c) { config_.calibration = c; }
  // The raw axis reading now (for calibration), 0 when no controller is open.
  int raw() const;

  // Opens a controller already plugged in before the first event (SDL also queues an
  // ADDED event for it; opening twice is harmless). Returns true if one was opened.
  bool openExisting(std::int64_t t_ns, InputTimeline& out, std::vector<DeviceEvent>& events);

 private:
  bool tryOpen(int device_index, std::int64_t t_ns, InputTimeline& out,
               std::vector<DeviceEvent>& events);

  GamepadConfig config_;
  SDL_GameControllerAxis axis_;
  SDL_GameController* pad_ = nullptr;
  SDL_JoystickID instance_ = -1;
  DeviceState state_ = DeviceState::Waiting;
  std::string name_;
  std::string guid_;
  double value_ = 0;
  std::vector<ButtonPress> presses_;
};

}  // namespace balance::ui
