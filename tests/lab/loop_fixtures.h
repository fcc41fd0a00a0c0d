#pragma once
// The set-up the window tests of the real-time loop share (tests/lab/reaction_window_test.cpp,
// report_rate_window_test.cpp, run_window_cli_test.cpp, session_loop_test.cpp): the loop's
// options for an unattended window, the session's info, the virtual joystick at rest before a
// loop opens it, and the text of a reaction-time block.

#include <SDL.h>

#include <string>

#include "lab/session_loop.h"
#include "protocols/session.h"
#include "tests/ui/window_fixtures.h"

namespace balance::testing {

// A loop nobody attends: `input` plays, trials start by themselves, frame() is false once the
// session has ended, a window of width x height px, no console.
inline lab::SessionLoopOptions unattendedLoop(const std::string& input, int width = 480,
                                              int height = 270) {
  lab::SessionLoopOptions o;
  o.input = input;
  o.window.width = width;
  o.window.height = height;
  o.console = false;
  o.auto_start = true;
  o.close_at_end = true;
  return o;
}

// A session of no subject in particular, played by `input`.
inline protocols::SessionInfo anonymousSession(const std::string& input) {
  protocols::SessionInfo info;
  info.subject = "-";
  info.input_source = input;
  return info;
}

// The stick at rest, and read, before a loop opens the controller: its position at opening is
// where the input starts (0), not the last run's final value.
inline void restJoystick(VirtualJoystick& joystick) {
  joystick.setAxis(0);
  SDL_JoystickUpdate();
}

// A protocol's `task = "reaction"` block: `repetitions` trials of `kind` (simple, choice) with
// a uniform foreperiod in [min_s, max_s] and no feedback; `more`: further lines of its
// [blocks.reaction] table.
inline std::string reactionBlock(const std::string& name, const std::string& kind, int repetitions,
                                 const std::string& min_s, const std::string& max_s,
                                 const std::string& more = "") {
  return "\n[[blocks]]\nname = \"" + name +
         "\"\ntask = \"reaction\"\nrepetitions = " + std::to_string(repetitions) +
         "\n[blocks.reaction]\nkind = \"" + kind +
         "\"\nforeperiod = { distribution = \"uniform\", min = " + min_s + ", max = " + max_s +
         " }\nfeedback = false\n" + more;
}

}  // namespace balance::testing
