#pragma once
// Runs a Session to its end without a window: the model subject or a script plays, and time
// is either virtual (as fast as the machine allows: timed phases are jumped to their
// deadlines and the physics runs flat out) or paced by a clock the caller supplies
// (--realtime; protocols/ reads no clock itself).
//
// Virtual time: the session clock advances by exactly the time each phase lasts (countdown,
// the trial's sim time, feedback, rest, breaks), so a virtual session's event times equal
// those of a real-time run of the same session.

#include <functional>

#include "protocols/script_input.h"
#include "protocols/session.h"

namespace balance::protocols {

// A wall clock for paced runs: seconds since any origin, and a way to wait.
class RunClock {
 public:
  virtual ~RunClock() = default;
  virtual double now() = 0;
  virtual void sleepUntil(double t) = 0;
};

struct HeadlessOptions {
  const InputScript* script = nullptr;  // null: the model subject plays (Session option)
  RunClock* clock = nullptr;            // null: virtual time, as fast as possible
  // Polled between steps; returning true aborts the session (e.g. on SIGINT).
  std::function<bool()> stop_requested;
};

// Reaction trials (protocols/reaction.h): the stimulus appears on the first frame of a
// kHeadlessFrameHz frame clock (frame k at k / kHeadlessFrameHz s after the running phase's
// start) at or after the foreperiod's end, and that frame's time is the onset; the response is
// the model's (onset + its seeded ex-Gaussian RT, its direction with the model's error rate;
// none in catch trials) or the script's (InputScript::firstResponse), at its own time, so the
// RT is not quantized to frames.
inline constexpr double kHeadlessFrameHz = 60.0;

// Drives `s` (not yet begun) to Finished. Instructions and "ready" are acknowledged at once
// and a pause is resumed at once (nobody is there to press a key).
void runHeadless(Session& s, const HeadlessOptions& o);

}  // namespace balance::protocols
