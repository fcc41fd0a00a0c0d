#pragma once
// Drains SDL's event queue once per frame: every event gets its steady_clock time and goes to
// the input device and to the console (ImGui). The time: a joystick event's recorded by the
// joystick poller (ui/input/joystick_stamps.h, to the microsecond) when the pump has the
// poller's table; any other event's, the earlier of its timestamp's upper bound (ui/input/
// event_clock.h, 1 ms stamps placed up to 3 ms late) and the moment the queue was emptied
// (an event in the queue happened before then).

#include <SDL.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "ui/input/event_clock.h"
#include "ui/input/input_device.h"
#include "ui/input/input_timeline.h"
#include "ui/input/joystick_stamps.h"

namespace balance::ui {

struct PumpResult {
  int events = 0;
  bool quit = false;  // window closed or SDL_QUIT
};

// The window an event belongs to (keyboard, mouse, text, window events), 0 for the others
// (controllers, quit).
Uint32 eventWindowId(const SDL_Event& e);

class EventPump {
 public:
  // Pumps and drains everything queued. device_window != 0: events of other windows (the
  // console's own window) do not reach the device: the mouse over the console does not
  // move the see-saw.
  PumpResult drain(InputDevice* device, InputTimeline& timeline,
                   std::vector<DeviceEvent>& device_events,
                   const std::function<void(const SDL_Event&)>& also = {},
                   Uint32 device_window = 0);
  const EventClock& clock() const { return clock_; }
  // The joystick poller's times of its events (null: every event by its SDL timestamp).
  void useJoystickStamps(JoystickStamps* stamps) { stamps_ = stamps; }

 private:
  EventClock clock_;
  JoystickStamps* stamps_ = nullptr;
  std::vector<SDL_Event> batch_;
};

}  // namespace balance::ui
