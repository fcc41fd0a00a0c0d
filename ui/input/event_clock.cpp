#include "ui/input/event_clock.h"

#include <SDL.h>

#include <algorithm>
#include <chrono>

namespace balance::ui {

void EventClock::calibrate(std::int64_t steady_ns, std::uint64_t sdl_ticks_ms) {
  offsets_[static_cast<std::size_t>(next_)] =
      steady_ns - static_cast<std::int64_t>(sdl_ticks_ms) * 1'000'000;
  next_ = (next_ + 1) % kWindow;
  count_ = std::min(count_ + 1, kWindow);
  offset_ = *std::min_element(offsets_.begin(), offsets_.begin() + count_);
  last_ticks_ = sdl_ticks_ms;
}

void EventClock::calibrateNow() {
  const std::uint64_t ticks = SDL_GetTicks64();
  const std::int64_t steady = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                  std::chrono::steady_clock::now().time_since_epoch())
                                  .count();
  calibrate(steady, ticks);
}

std::int64_t EventClock::toSteady(std::uint32_t stamp_ms) const {
  // The 64-bit tick count of the stamp: the latest value <= last_ticks_ with these low bits.
  const auto back = static_cast<std::uint32_t>(static_cast<std::uint32_t>(last_ticks_) - stamp_ms);
  const std::uint64_t ticks = last_ticks_ >= back ? last_ticks_ - back : stamp_ms;
  // offset_ >= true offset - 1 ms and true time < true offset + (stamp + 1) ms.
  return offset_ + static_cast<std::int64_t>(ticks + 2) * 1'000'000;
}

}  // namespace balance::ui
