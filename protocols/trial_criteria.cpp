#include "protocols/trial_criteria.h"

#include <cmath>
#include <sstream>

#include "sim/spec_error.h"

namespace balance::protocols {

TrialCriteria::TrialCriteria(const TrialSpec& spec, const sim::Plant& plant, double dt)
    : mode_(spec.success.mode), hold_steps_(std::llround(spec.success.hold / dt)) {
  std::ostringstream why;
  for (const auto& [name, bound] : spec.success.within) {
    const int i = plant.stateIndex(name);
    if (i < 0) throw sim::SpecError("success.within: unknown state variable '" + name + "'");
    bounds_.emplace_back(i, bound);
    why << (bounds_.size() > 1 ? ", " : "") << "|" << name << "| <= " << bound;
  }
  why << " for " << spec.success.hold << " s";
  hold_reason_ = why.str();
}

std::optional<TrialEnding> TrialCriteria::afterStep(const sim::TrialRun& run) {
  const sim::Simulation& s = run.simulation();
  if (run.fell()) {
    return TrialEnding{TrialOutcome::Fell, s.failureTime(), s.failure()};
  }
  if (mode_ == SuccessCriterion::Mode::Hold) {
    bool inside = true;
    for (const auto& [i, bound] : bounds_) inside = inside && std::abs(s.state()[i]) <= bound;
    inside_ = inside ? inside_ + 1 : 0;
    if (inside_ >= hold_steps_) {
      return TrialEnding{TrialOutcome::Succeeded, s.time(), hold_reason_};
    }
  }
  if (run.reachedEnd()) {
    if (mode_ == SuccessCriterion::Mode::Survive) {
      return TrialEnding{TrialOutcome::Succeeded, s.time(),
                         "no failure within the trial's duration"};
    }
    return TrialEnding{TrialOutcome::TimedOut, s.time(),
                       "duration reached without " + hold_reason_};
  }
  return std::nullopt;
}

}  // namespace balance::protocols
