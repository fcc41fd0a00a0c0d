#include "ui/input/event_pump.h"

#include <algorithm>
#include <chrono>

namespace balance::ui {

Uint32 eventWindowId(const SDL_Event& e) {
  switch (e.type) {
    case SDL_WINDOWEVENT:
      return e.window.windowID;
    case SDL_KEYDOWN:
    case SDL_KEYUP:
      return e.key.windowID;
    case SDL_TEXTEDITING:
      return e.edit.windowID;
    case SDL_TEXTINPUT:
      return e.text.windowID;
    case SDL_MOUSEMOTION:
      return e.motion.windowID;
    case SDL_MOUSEBUTTONDOWN:
    case SDL_MOUSEBUTTONUP:
      return e.button.windowID;
    case SDL_MOUSEWHEEL:
      return e.wheel.windowID;
    default:
      return 0;
  }
}

PumpResult EventPump::drain(InputDevice* device, InputTimeline& timeline,
                            std::vector<DeviceEvent>& device_events,
                            const std::function<void(const SDL_Event&)>& also,
                            Uint32 device_window) {
  clock_.calibrateNow();
  SDL_PumpEvents();
  batch_.clear();
  SDL_Event e;
  while (SDL_PeepEvents(&e, 1, SDL_GETEVENT, SDL_FIRSTEVENT, SDL_LASTEVENT) > 0)
    batch_.push_back(e);
  const std::int64_t drained = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::steady_clock::now().time_since_epoch())
                                   .count();
  PumpResult r;
  for (const SDL_Event& ev : batch_) {
    e = ev;
    ++r.events;
    std::int64_t t = std::min(clock_.toSteady(e.common.timestamp), drained);
    if (stamps_ != nullptr && JoystickStamps::isJoystickEvent(e.type)) {
      if (const auto queued = stamps_->take(e)) t = std::min(*queued, drained);
    }
    const Uint32 w = eventWindowId(e);
    if (device != nullptr && (device_window == 0 || w == 0 || w == device_window)) {
      device->handle(e, t, timeline, device_events);
    }
    if (also) also(e);
    if (e.type == SDL_QUIT ||
        (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE)) {
      r.quit = true;
    }
  }
  return r;
}

}  // namespace balance::ui
