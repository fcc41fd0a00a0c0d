#include "ui/input/joystick_stamps.h"

#include <algorithm>
#include <cstring>

namespace balance::ui {

void JoystickStamps::record(const SDL_Event& e, std::int64_t t_ns) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (entries_.size() >= kCapacity) entries_.pop_front();
  entries_.push_back({e, t_ns});
}

std::optional<std::int64_t> JoystickStamps::take(const SDL_Event& e) {
  const std::lock_guard<std::mutex> lock(mutex_);
  // The same event: SDL queues a byte-for-byte copy of what its watches saw.
  const auto it = std::find_if(entries_.begin(), entries_.end(), [&e](const Entry& x) {
    return std::memcmp(&x.event, &e, sizeof(SDL_Event)) == 0;
  });
  if (it == entries_.end()) {
    ++unmatched_;
    return std::nullopt;
  }
  const std::int64_t t = it->t_ns;
  entries_.erase(entries_.begin(), std::next(it));
  ++matched_;
  return t;
}

std::size_t JoystickStamps::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

std::int64_t JoystickStamps::matched() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return matched_;
}

std::int64_t JoystickStamps::unmatched() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return unmatched_;
}

}  // namespace balance::ui
