#include "ui/input/gamepad_input.h"

#include <stdexcept>

namespace balance::ui {

GamepadInput::GamepadInput(GamepadConfig config)
    : config_(std::move(config)),
      axis_(SDL_GameControllerGetAxisFromString(config_.axis.c_str())),
      guid_(config_.guid) {
  if (axis_ == SDL_CONTROLLER_AXIS_INVALID) {
    throw std::runtime_error("unknown joystick axis '" + config_.axis +
                             "' (accepted: leftx, lefty, rightx, righty, lefttrigger, "
                             "righttrigger)");
  }
}

GamepadInput::~GamepadInput() {
  if (pad_ != nullptr) SDL_GameControllerClose(pad_);
}

int GamepadInput::raw() const {
  return pad_ ? SDL_GameControllerGetAxis(pad_, axis_) : 0;
}

bool GamepadInput::tryOpen(int device_index, std::int64_t t_ns, InputTimeline& out,
                           std::vector<DeviceEvent>& events) {
  if (pad_ != nullptr || !SDL_IsGameController(device_index)) return false;
  char guid[64] = {};
  SDL_JoystickGetGUIDString(SDL_JoystickGetDeviceGUID(device_index), guid, sizeof guid);
  // Once a controller has been used, only the same one (same GUID) may take its place.
  if (!guid_.empty() && guid_ != guid) return false;
  pad_ = SDL_GameControllerOpen(device_index);
  if (pad_ == nullptr) return false;
  instance_ = SDL_JoystickInstanceID(SDL_GameControllerGetJoystick(pad_));
  const char* n = SDL_GameControllerName(pad_);
  name_ = n ? n : "game controller";
  guid_ = guid;
  const bool back = state_ == DeviceState::Lost;
  state_ = DeviceState::Connected;
  events.push_back({back ? DeviceEvent::Kind::Back : DeviceEvent::Kind::Connected, t_ns, name_});
  // The stick's current position is the input from now on.
  value_ = config_.calibration.normalize(raw());
  out.push(t_ns, value_);
  return true;
}

bool GamepadInput::openExisting(std::int64_t t_ns, InputTimeline& out,
                                std::vector<DeviceEvent>& events) {
  for (int i = 0; i < SDL_NumJoysticks() && pad_ == nullptr; ++i) tryOpen(i, t_ns, out, events);
  return pad_ != nullptr;
}

void GamepadInput::handle(const SDL_Event& e, std::int64_t t_ns, InputTimeline& out,
                          std::vector<DeviceEvent>& events) {
  switch (e.type) {
    case SDL_CONTROLLERDEVICEADDED:
      tryOpen(e.cdevice.which, t_ns, out, events);  // `which` is a device index here
      break;
    case SDL_CONTROLLERDEVICEREMOVED:
      if (pad_ != nullptr && e.cdevice.which == instance_) {  // an instance id here
        SDL_GameControllerClose(pad_);
        pad_ = nullptr;
        instance_ = -1;
        state_ = DeviceState::Lost;
        events.push_back({DeviceEvent::Kind::Lost, t_ns, name_});
      }
      break;
    case SDL_CONTROLLERAXISMOTION:
      if (pad_ != nullptr && e.caxis.which == instance_ && e.caxis.axis == axis_) {
        value_ = config_.calibration.normalize(e.caxis.value);
        out.push(t_ns, value_);
      }
      break;
    case SDL_CONTROLLERBUTTONDOWN:
      if (pad_ != nullptr && e.cbutton.which == instance_) {
        presses_.push_back({t_ns, e.cbutton.button});
      }
      break;
    default:
      break;
  }
}

void GamepadInput::takePresses(std::vector<ButtonPress>& out) {
  out.insert(out.end(), presses_.begin(), presses_.end());
  presses_.clear();
}

}  // namespace balance::ui
