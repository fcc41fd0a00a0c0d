#pragma once
// Drains SDL's event queue once per frame: every event gets its steady_clock time
// (ui/input/event_clock.h) and goes to the input device and to the console (ImGui).

#include <SDL.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "ui/input/event_clock.h"
#include "ui/input/input_device.h"
#include "ui/input/input_timeline.h"

namespace balance::ui {

struct PumpResult {
  int events = 0;
  bool quit = false;  // window closed or SDL_QUIT
};

class EventPump {
 public:
  // Pumps and drains everything queued. `now_ns` is steady_clock now (read just before).
  PumpResult drain(std::int64_t now_ns, InputDevice* device, InputTimeline& timeline,
                   std::vector<DeviceEvent>& device_events,
                   const std::function<void(const SDL_Event&)>& also = {});
  const EventClock& clock() const { return clock_; }

 private:
  EventClock clock_;
};

}  // namespace balance::ui
