#pragma once
// When each joystick and game-controller event was made, on the steady_clock line to the
// microsecond: the time the joystick poller (ui/input/joystick_poller.h) queued it, kept in a
// side table the event pump (ui/input/event_pump.h) reads as it drains the event, in place of
// the event's SDL timestamp.
//
// Why. SDL 2 stamps an event with SDL_GetTicks(), whole milliseconds, and ui/input/
// event_clock.h can only place a stamp s at the latest time it allows (offset + (s + 2) ms,
// with a ~1 ms offset estimate): never early, but up to 3 ms late, and 1.4 ms late at the
// median (tests/lab/reaction_window_test.cpp before this table). A reaction time wants the
// device's change to within 1 ms; the physics' latest-event rule gains the same.
//
// How, and why this way. SDL calls its event watches (SDL_AddEventWatch) synchronously inside
// SDL_PushEvent, on the pushing thread, just before the event enters the queue. A joystick's
// events are pushed by SDL_JoystickUpdate, i.e. on the poller's thread, right after the update
// read the device; the game controller's own events are pushed from SDL's watch on the
// joystick's, within the same call (measured with SDL 2.26.5: axis, button, added and removed
// events of a virtual controller are all watched on the poller's thread, in queue order). So
// steady_clock::now() in the watch is a time after the device's change (the update read it
// under SDL's joystick lock, which SDL_JoystickSetVirtual* and the drivers' reads also take)
// and within one poll period plus the poller's lateness of it: precise and still causal.
// The alternative, the poller reading axis and button state after each update and handing its
// own changes to the loop, would redo what SDL's game controller layer does (its mappings,
// the devices' comings and goings) beside it; with the watch every event still goes through
// SDL's queue and the devices exactly as before, and only its time is better known.
//
// Matching. The pump looks an event up by its whole content (SDL copies into its queue the
// event the watch saw, timestamp included, byte for byte), oldest entry first. SDL's queue is
// first in, first out and the pump drains it all, so entries older than the match belong to
// events that never reached the pump (SDL_FlushEvent) and are dropped with it. An event with
// no entry (pushed on another thread, or before the table existed) keeps its SDL timestamp.
//
// The mouse and the keyboard are not helped: SDL 2 reads X11's events in SDL_PumpEvents, on
// the loop's thread, once a frame; their events keep event_clock.h's rule (resolution 1 ms
// stamps, placed up to 3 ms late) and are capped at the moment the pump drained them.

#include <SDL.h>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>

namespace balance::ui {

class JoystickStamps {
 public:
  // Entries kept at most (a loop that stopped draining): the oldest go first.
  static constexpr std::size_t kCapacity = 4096;

  // Joystick and game-controller events (SDL_JOYAXISMOTION .. SDL_CONTROLLERSENSORUPDATE).
  static bool isJoystickEvent(Uint32 type) {
    return type >= SDL_JOYAXISMOTION && type < SDL_FINGERDOWN;
  }

  // The event `e` was queued at steady_clock time t_ns (called by the poller's watch).
  void record(const SDL_Event& e, std::int64_t t_ns);
  // The time recorded for the event `e` just drained from SDL's queue (and forgets it and
  // every older entry), or nullopt if none was recorded.
  std::optional<std::int64_t> take(const SDL_Event& e);

  std::size_t size() const;
  std::int64_t matched() const;    // take() calls that found their event
  std::int64_t unmatched() const;  // take() calls that did not

 private:
  struct Entry {
    SDL_Event event;
    std::int64_t t_ns;
  };
  mutable std::mutex mutex_;
  std::deque<Entry> entries_;
  std::int64_t matched_ = 0;
  std::int64_t unmatched_ = 0;
};

}  // namespace balance::ui
