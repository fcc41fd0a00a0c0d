#pragma once
// SDL event timestamps (milliseconds since SDL_Init, 32 bits) on the steady_clock time line
// (nanoseconds) that the real-time loop runs on.
//
// SDL 2.26 stamps an event when it is queued (during SDL_PumpEvents) with SDL_GetTicks(),
// truncated to the millisecond, from CLOCK_MONOTONIC_RAW; steady_clock is CLOCK_MONOTONIC.
// The two differ by an offset and a slow drift (NTP slewing, parts per million), so the
// offset is re-estimated every frame from back-to-back readings of both clocks, keeping the
// smallest of the last kWindow (truncation only ever adds to the difference). An event
// stamped s ms is placed at the END of its millisecond, so it is never applied to a physics
// step that started before the event happened; the cost is at most 1 ms of extra latency.

#include <array>
#include <cstdint>

namespace balance::ui {

class EventClock {
 public:
  static constexpr int kWindow = 256;  // readings kept for the offset estimate

  // One pair of readings taken back to back: steady_clock (ns) and SDL_GetTicks64() (ms).
  void calibrate(std::int64_t steady_ns, std::uint64_t sdl_ticks_ms);
  // steady_clock time (ns) of an event stamped `stamp_ms` (SDL_Event::common.timestamp).
  std::int64_t toSteady(std::uint32_t stamp_ms) const;
  bool calibrated() const { return count_ > 0; }

 private:
  std::array<std::int64_t, kWindow> offsets_{};
  int count_ = 0;
  int next_ = 0;
  std::int64_t offset_ = 0;      // ns, steady - ticks, smallest in the window
  std::uint64_t last_ticks_ = 0;  // ms, for unwrapping 32-bit stamps
};

}  // namespace balance::ui
