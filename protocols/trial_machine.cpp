#include "protocols/trial_machine.h"

#include "sim/enum_names.h"

namespace balance::protocols {

std::string phaseName(TrialPhase p) {
  static constexpr std::string_view kPhaseNames[] = {"ready",    "countdown", "running",
                                                     "feedback", "rest",      "done"};
  return std::string(sim::enumName(p, kPhaseNames));
}

std::string outcomeName(TrialOutcome o) {
  static constexpr std::string_view kOutcomeNames[] = {"",          "fell",    "succeeded",
                                                       "timed_out", "aborted", "responded"};
  return std::string(sim::enumName(o, kOutcomeNames));
}

TrialStateMachine::TrialStateMachine(TrialTiming timing) : timing_(timing) {}

void TrialStateMachine::enter(TrialPhase p, double at) {
  transitions_.push_back({phase_, p, at});
  phase_ = p;
  phase_start_ = at;
}

double TrialStateMachine::length(TrialPhase p) const {
  switch (p) {
    case TrialPhase::Countdown:
      return timing_.countdown;
    case TrialPhase::Feedback:
      return timing_.feedback;
    case TrialPhase::Rest:
      return timing_.rest;
    default:
      return std::numeric_limits<double>::infinity();
  }
}

bool TrialStateMachine::start(double now) {
  if (phase_ != TrialPhase::Ready) return false;
  enter(TrialPhase::Countdown, now);
  update(now);
  return true;
}

void TrialStateMachine::update(double now) {
  for (;;) {
    const double end = deadline();
    if (!(end <= now)) return;
    switch (phase_) {
      case TrialPhase::Countdown:
        enter(TrialPhase::Running, end);
        break;
      case TrialPhase::Feedback:
        enter(TrialPhase::Rest, end);
        break;
      case TrialPhase::Rest:
        enter(TrialPhase::Done, end);
        break;
      default:
        return;
    }
  }
}

bool TrialStateMachine::finish(TrialOutcome outcome, double now) {
  if (phase_ != TrialPhase::Running) return false;
  if (outcome != TrialOutcome::Fell && outcome != TrialOutcome::Succeeded &&
      outcome != TrialOutcome::TimedOut && outcome != TrialOutcome::Responded) {
    return false;
  }
  outcome_ = outcome;
  enter(TrialPhase::Feedback, now);
  update(now);
  return true;
}

bool TrialStateMachine::abort(double now) {
  if (phase_ != TrialPhase::Countdown && phase_ != TrialPhase::Running) return false;
  outcome_ = TrialOutcome::Aborted;
  enter(TrialPhase::Feedback, now);
  update(now);
  return true;
}

double TrialStateMachine::deadline() const {
  switch (phase_) {
    case TrialPhase::Countdown:
    case TrialPhase::Feedback:
    case TrialPhase::Rest:
      return phase_start_ + length(phase_);
    default:
      return std::numeric_limits<double>::infinity();
  }
}

}  // namespace balance::protocols
