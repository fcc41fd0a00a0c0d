#pragma once
// Reads the joysticks on a thread of its own every kPollPeriod, so that each of a device's
// reports is stamped when it arrives, not when the frame loop next pumps its events, and
// records that moment to the microsecond for each event it produces (ui/input/
// joystick_stamps.h: an SDL event watch on this thread).
//
// Why: SDL 2 stamps a joystick event with SDL_GetTicks() at the moment SDL_JoystickUpdate
// reads the device, and SDL_PumpEvents (once per frame in the loop) is otherwise the only
// caller. The physics takes each step's input from the event times (lab/session_loop.cpp,
// "latest-event rule"), so with per-frame pumping a hand's motion reached the physics as a
// staircase of one step per frame (16.7 ms at 60 Hz, longer when a frame is late) whatever
// the device's report rate, and a late frame's catch-up was one jump of the input (issue 18,
// measured: tests/lab/report_rate_window_test.cpp). SDL's joystick functions lock the
// joystick list (SDL_LockJoysticks), and SDL_JoystickUpdate may be called from any thread;
// the events it queues go through SDL's thread-safe event queue and are drained by the loop
// as before. While the poller runs, SDL_PumpEvents leaves the joysticks to it
// (SDL_HINT_AUTO_UPDATE_JOYSTICKS = 0), so every stamp is the poller's.
//
// The period. An event's recorded time is that of the first update after the device's change:
// late by up to one period, plus the thread's wake-up lateness. A reaction time is wanted to
// within 1 ms (issue 13), so the period is half of that, leaving 0.5 ms for the wake-up
// (SCHED_FIFO where allowed; timing() says how late it was). A USB device at its fastest
// reports every 1 ms (125-1000 Hz): polling at 2 kHz takes each report within 0.5 ms of its
// arrival. An update of SDL's Linux joysticks is a non-blocking read per device.
//
// The mouse is not helped: SDL 2 reads X11's events, and stamps them, in SDL_PumpEvents.
//
// SDL's joystick and events subsystems must be initialised for the poller's whole life.

#include <SDL.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

#include "ui/input/joystick_stamps.h"

namespace balance::ui {

inline constexpr std::chrono::microseconds kPollPeriod{500};

class JoystickPoller {
 public:
  explicit JoystickPoller(std::chrono::microseconds period = kPollPeriod);
  ~JoystickPoller();
  JoystickPoller(const JoystickPoller&) = delete;
  JoystickPoller& operator=(const JoystickPoller&) = delete;

  // Whether the thread runs at real-time priority (SCHED_FIFO 1).
  bool realtime() const { return realtime_; }
  std::chrono::microseconds period() const { return period_; }
  // The steady_clock time each joystick event was queued (for ui::EventPump).
  JoystickStamps& stamps() { return stamps_; }
  const JoystickStamps& stamps() const { return stamps_; }

  // How late the updates started against their schedule.
  struct Timing {
    std::int64_t updates = 0;
    std::int64_t late_over_half_period = 0;  // updates later than period / 2
    std::int64_t max_late_ns = 0;
  };
  Timing timing() const;

 private:
  void run();
  static int SDLCALL watch(void* self, SDL_Event* e);

  std::chrono::microseconds period_;
  JoystickStamps stamps_;
  std::atomic<bool> stop_{false};
  std::atomic_flag started_;  // set once realtime_ is known
  bool realtime_ = false;
  std::atomic<std::int64_t> updates_{0};
  std::atomic<std::int64_t> late_updates_{0};
  std::atomic<std::int64_t> max_late_ns_{0};
  std::thread thread_;
};

}  // namespace balance::ui
