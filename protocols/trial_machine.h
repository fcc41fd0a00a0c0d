#pragma once
// The trial state machine, the same for the GUI and the headless runner:
//
//   ready -> countdown -> running -> (fell | succeeded | timed_out | aborted)
//         -> feedback -> rest -> done
//
// It owns no clock: every call takes the session time `now` (s, any origin, never
// decreasing), and timed phases end at exact deadlines (phase start + length), not at the
// time of the call that notices, so a frame-driven caller and a jump-to-deadline caller
// see the same transition times. `running` ends only when the caller says how
// (finish(); the session decides from the physics) or on abort(). A phase of length 0 is
// passed through (its transition is still recorded).

#include <limits>
#include <string>
#include <vector>

#include "protocols/trial_spec.h"

namespace balance::protocols {

enum class TrialPhase { Ready, Countdown, Running, Feedback, Rest, Done };
// Responded: a reaction trial's running phase ended (its outcome is the ReactionRecord's).
enum class TrialOutcome { None, Fell, Succeeded, TimedOut, Aborted, Responded };

std::string phaseName(TrialPhase p);      // "ready", "countdown", ...
std::string outcomeName(TrialOutcome o);  // "", "fell", "succeeded", "timed_out", "aborted"

struct PhaseTransition {
  TrialPhase from;
  TrialPhase to;
  double at;  // session time (s)
};

class TrialStateMachine {
 public:
  explicit TrialStateMachine(TrialTiming timing);

  TrialPhase phase() const { return phase_; }
  TrialOutcome outcome() const { return outcome_; }
  double phaseStart() const { return phase_start_; }
  const TrialTiming& timing() const { return timing_; }

  // ready -> countdown (and on to running if the countdown is 0). False in any other phase.
  bool start(double now);
  // Ends the timed phases whose deadline is <= now: countdown -> running,
  // feedback -> rest -> done.
  void update(double now);
  // running -> feedback with a physical outcome (fell, succeeded, timed_out). False if not
  // running or the outcome is not one of those.
  bool finish(TrialOutcome outcome, double now);
  // countdown or running -> feedback with outcome aborted. False in other phases (in
  // feedback or rest the outcome is already decided; before start there is no trial yet).
  bool abort(double now);

  // Session time at which update() will next change the phase; +inf while the machine waits
  // for start() or finish().
  double deadline() const;

  // Every transition so far, in order (the session logs them).
  const std::vector<PhaseTransition>& transitions() const { return transitions_; }

 private:
  void enter(TrialPhase p, double at);
  double length(TrialPhase p) const;

  TrialTiming timing_;
  TrialPhase phase_ = TrialPhase::Ready;
  TrialOutcome outcome_ = TrialOutcome::None;
  double phase_start_ = 0.0;
  std::vector<PhaseTransition> transitions_;
};

}  // namespace balance::protocols
