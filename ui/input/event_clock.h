#pragma once
// SDL event timestamps (milliseconds since SDL_Init, 32 bits) on the steady_clock time line
// (nanoseconds) that the real-time loop runs on.
//
// SDL 2.26 stamps an event with SDL_GetTicks() when it queues it (during SDL_PumpEvents).
// Measured here: SDL's tick count is not the floor of the elapsed milliseconds but runs up
// to 1 ms ahead of it for part of every second (steady - ticks spreads over 2 ms, not 1; it
// truncates a signed nanosecond difference toward zero), and it comes from its own clock.
// So the offset is re-estimated every frame from a pair of readings taken SDL first,
// steady_clock second (a delay between the two reads only makes steady - ticks larger),
// keeping the smallest of the last kWindow pairs: at least the true offset minus 1 ms. An
// event stamped s ms then happened before offset + (s + 2) ms, and is placed there: never
// before it happened, so it is never applied to a physics step that started earlier. The
// event pump also caps each event's time at the moment the queue was drained (ui/input/
// event_pump.h), which is the tighter bound for events queued during that pump.

#include <array>
#include <cstdint>

namespace balance::ui {

class EventClock {
 public:
  static constexpr int kWindow = 64;  // readings kept for the offset estimate (~1 s at 60 Hz)

  // One pair of readings: SDL_GetTicks64() (ms) read FIRST, then steady_clock (ns).
  void calibrate(std::int64_t steady_ns, std::uint64_t sdl_ticks_ms);
  // Takes such a pair now and calibrates with it.
  void calibrateNow();
  // steady_clock time (ns) of an event stamped `stamp_ms` (SDL_Event::common.timestamp).
  std::int64_t toSteady(std::uint32_t stamp_ms) const;
  bool calibrated() const { return count_ > 0; }

 private:
  std::array<std::int64_t, kWindow> offsets_{};
  int count_ = 0;
  int next_ = 0;
  std::int64_t offset_ = 0;       // ns, steady - ticks, smallest in the window
  std::uint64_t last_ticks_ = 0;  // ms, for unwrapping 32-bit stamps
};

}  // namespace balance::ui
