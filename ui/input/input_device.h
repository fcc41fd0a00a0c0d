#pragma once
// The subject's input device behind one interface: mouse, joystick/gamepad, keyboard.
// Each turns SDL events (their timestamps already on the steady_clock line) into samples of
// the normalized input u in [-1, 1] on an InputTimeline, and reports losing and regaining
// its hardware (device_lost / device_back). A device with buttons (the gamepad) also keeps
// its button presses, a reaction trial's responses (lab/session_loop.h).

#include <SDL.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ui/input/input_timeline.h"

namespace balance::ui {

enum class DeviceState { Waiting, Connected, Lost };  // Waiting: none plugged in yet

struct DeviceEvent {
  enum class Kind { Lost, Back, Connected };
  Kind kind;
  std::int64_t t_ns = 0;
  std::string detail;  // device name
};

// A button pressed, at its event's time.
struct ButtonPress {
  std::int64_t t_ns = 0;  // steady_clock time of the event
  int button = 0;         // SDL_GameControllerButton (0 a, 1 b, 2 x, 3 y, ...)
};

std::string_view deviceEventName(DeviceEvent::Kind k);  // "device_lost", "device_back", ...
std::string_view deviceStateName(DeviceState s);        // "waiting", "connected", "lost"

class InputDevice {
 public:
  virtual ~InputDevice() = default;
  virtual std::string_view kind() const = 0;  // "mouse", "joystick", "keyboard"
  virtual std::string name() const = 0;       // as the system names it
  virtual std::string id() const = 0;         // stable identifier (GUID), may be empty
  virtual DeviceState state() const = 0;
  // One event; samples go to `out`, state changes to `events`.
  virtual void handle(const SDL_Event& e, std::int64_t t_ns, InputTimeline& out,
                      std::vector<DeviceEvent>& events) = 0;
  // The value of the latest sample this device produced.
  virtual double value() const = 0;
  // Moves the buttons pressed since the last call, oldest first, to the end of `out` (a
  // device without buttons has none).
  virtual void takePresses(std::vector<ButtonPress>& /*out*/) {}
};

// A device that is always there (the system's mouse, its keyboard): connected, no id, named
// by its kind; the derived device's handle() sets value_.
class SystemInputDevice : public InputDevice {
 public:
  explicit SystemInputDevice(std::string_view kind) : kind_(kind) {}
  std::string_view kind() const override { return kind_; }
  std::string name() const override { return std::string(kind_); }
  std::string id() const override { return ""; }
  DeviceState state() const override { return DeviceState::Connected; }
  double value() const override { return value_; }

 protected:
  double value_ = 0;

 private:
  std::string_view kind_;  // a literal
};

}  // namespace balance::ui
