#include "ui/input/joystick_poller.h"

#include <pthread.h>
#include <sched.h>

namespace balance::ui {

namespace {

// The poller whose thread this is (null on every other thread): its watch records only the
// events its own updates push.
thread_local const JoystickPoller* t_polling = nullptr;

std::int64_t steadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

JoystickPoller::JoystickPoller(std::chrono::microseconds period) : period_(period) {
  SDL_SetHint(SDL_HINT_AUTO_UPDATE_JOYSTICKS, "0");
  SDL_AddEventWatch(&JoystickPoller::watch, this);
  thread_ = std::thread([this] { run(); });
  started_.wait(false);
}

JoystickPoller::~JoystickPoller() {
  stop_ = true;
  thread_.join();
  SDL_DelEventWatch(&JoystickPoller::watch, this);
  SDL_SetHint(SDL_HINT_AUTO_UPDATE_JOYSTICKS, "1");
}

int SDLCALL JoystickPoller::watch(void* self, SDL_Event* e) {
  // Inside SDL_PushEvent, before the event is queued (ui/input/joystick_stamps.h).
  auto* p = static_cast<JoystickPoller*>(self);
  if (t_polling == p && JoystickStamps::isJoystickEvent(e->type)) p->stamps_.record(*e, steadyNs());
  return 1;  // ignored by SDL for watches
}

JoystickPoller::Timing JoystickPoller::timing() const {
  return {updates_.load(), late_updates_.load(), max_late_ns_.load()};
}

void JoystickPoller::run() {
  t_polling = this;
  // A wake-up every half millisecond that runs for microseconds: real-time priority keeps a
  // loaded machine (a build, the identification worker, the frame loop itself) from delaying
  // the stamps, and costs the others nothing measurable. Refused without the privilege (root,
  // or an rtprio limit in /etc/security/limits.conf): the poller then runs at normal priority.
  sched_param p{};
  p.sched_priority = 1;
  realtime_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  started_.test_and_set();
  started_.notify_all();
  const std::int64_t half_period_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(period_).count() / 2;
  // Absolute wake-up times: a late wake-up does not shift the ones after it.
  auto next = std::chrono::steady_clock::now();
  while (!stop_.load(std::memory_order_relaxed)) {
    const std::int64_t late = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                  std::chrono::steady_clock::now() - next)
                                  .count();
    updates_.fetch_add(1, std::memory_order_relaxed);
    if (late > half_period_ns) late_updates_.fetch_add(1, std::memory_order_relaxed);
    if (late > max_late_ns_.load(std::memory_order_relaxed)) max_late_ns_.store(late);
    SDL_JoystickUpdate();
    next += period_;
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now;
    std::this_thread::sleep_until(next);
  }
  t_polling = nullptr;
}

}  // namespace balance::ui
