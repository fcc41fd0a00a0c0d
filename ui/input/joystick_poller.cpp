#include "ui/input/joystick_poller.h"

#include <SDL.h>
#include <pthread.h>
#include <sched.h>

namespace balance::ui {

JoystickPoller::JoystickPoller(std::chrono::microseconds period) : period_(period) {
  SDL_SetHint(SDL_HINT_AUTO_UPDATE_JOYSTICKS, "0");
  thread_ = std::thread([this] { run(); });
  started_.wait(false);
}

JoystickPoller::~JoystickPoller() {
  stop_ = true;
  thread_.join();
  SDL_SetHint(SDL_HINT_AUTO_UPDATE_JOYSTICKS, "1");
}

void JoystickPoller::run() {
  // A wake-up a millisecond that runs for microseconds: real-time priority keeps a loaded
  // machine (a build, the identification worker, the frame loop itself) from delaying the
  // stamps, and costs the others nothing measurable. Refused without the privilege (root, or
  // an rtprio limit in /etc/security/limits.conf): the poller then runs at normal priority.
  sched_param p{};
  p.sched_priority = 1;
  realtime_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  started_.test_and_set();
  started_.notify_all();
  // Absolute wake-up times: a late wake-up does not shift the ones after it.
  auto next = std::chrono::steady_clock::now();
  while (!stop_.load(std::memory_order_relaxed)) {
    SDL_JoystickUpdate();
    next += period_;
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now;
    std::this_thread::sleep_until(next);
  }
}

}  // namespace balance::ui
