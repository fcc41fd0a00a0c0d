#include "ui/input/event_pump.h"

namespace balance::ui {

PumpResult EventPump::drain(std::int64_t now_ns, InputDevice* device, InputTimeline& timeline,
                            std::vector<DeviceEvent>& device_events,
                            const std::function<void(const SDL_Event&)>& also) {
  clock_.calibrate(now_ns, SDL_GetTicks64());
  SDL_PumpEvents();
  PumpResult r;
  SDL_Event e;
  while (SDL_PeepEvents(&e, 1, SDL_GETEVENT, SDL_FIRSTEVENT, SDL_LASTEVENT) > 0) {
    ++r.events;
    const std::int64_t t = clock_.toSteady(e.common.timestamp);
    if (device != nullptr) device->handle(e, t, timeline, device_events);
    if (also) also(e);
    if (e.type == SDL_QUIT ||
        (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE)) {
      r.quit = true;
    }
  }
  return r;
}

}  // namespace balance::ui
