#pragma once
// Reads the joysticks every millisecond on a thread of its own, so that each of a device's
// reports is stamped when it arrives, not when the frame loop next pumps its events.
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
// The mouse is not helped: SDL 2 reads X11's events, and stamps them, in SDL_PumpEvents.
//
// SDL's joystick subsystem must be initialised for the poller's whole life.

#include <atomic>
#include <chrono>
#include <thread>

namespace balance::ui {

class JoystickPoller {
 public:
  explicit JoystickPoller(std::chrono::microseconds period = std::chrono::microseconds(1000));
  ~JoystickPoller();
  JoystickPoller(const JoystickPoller&) = delete;
  JoystickPoller& operator=(const JoystickPoller&) = delete;

  // Whether the thread runs at real-time priority (SCHED_FIFO 1).
  bool realtime() const { return realtime_; }

 private:
  void run();

  std::chrono::microseconds period_;
  std::atomic<bool> stop_{false};
  std::atomic_flag started_;  // set once realtime_ is known
  bool realtime_ = false;
  std::thread thread_;
};

}  // namespace balance::ui
