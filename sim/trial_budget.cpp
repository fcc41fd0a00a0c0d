#include "sim/trial_budget.h"

#include <cmath>

#include "sim/significant.h"

namespace balance::sim {

namespace {

std::string g(double v) {
  return significant(v, 6);
}

}  // namespace

double delayHistorySteps(double delays_s, double dt) {
  return std::ceil(delays_s / dt) + 3.0 + std::ceil(kExtraHistorySeconds / dt);
}

std::optional<BudgetExcess> trialBudgetExcess(const TrialConfig& c) {
  const struct {
    BudgetField field;
    double value;
  } each[] = {{BudgetField::ReactionDelay, c.reaction_delay},
              {BudgetField::VisualDelay, c.visual_delay},
              {BudgetField::MotorDelay, c.actuator.motor_delay}};
  for (const auto& d : each) {
    if (d.value > kMaxDelaySeconds) {
      return BudgetExcess{d.field, g(d.value) +
                                       " s is longer than the longest delay a trial may "
                                       "have, " +
                                       g(kMaxDelaySeconds) + " s"};
    }
  }
  if (!(c.dt > 0.0) || !std::isfinite(c.dt) || !(c.duration >= 0.0)) return std::nullopt;
  const double steps = c.duration / c.dt;
  if (steps > kMaxTrialSteps) {
    // Blame the duration when it is too long even at the default 1 kHz step.
    const bool duration = c.duration > kMaxTrialSteps * 1e-3;
    const std::string cost = g(steps) + " physics steps (duration " + g(c.duration) + " s / dt " +
                             g(c.dt) + " s); the limit is " + g(kMaxTrialSteps) +
                             " steps per trial";
    if (duration) {
      return BudgetExcess{BudgetField::Duration,
                          g(c.duration) + " s makes " + cost + ": choose a shorter trial"};
    }
    return BudgetExcess{BudgetField::Dt, g(c.dt) + " s makes " + cost + ": choose a larger dt"};
  }
  const double delays = c.reaction_delay + c.visual_delay + c.actuator.motor_delay;
  const double history = delayHistorySteps(delays, c.dt);
  if (history > kMaxHistorySteps) {
    return BudgetExcess{BudgetField::Dt, g(c.dt) + " s makes a delay history of " + g(history) +
                                             " states (" + g(delays) + " s of delay + " +
                                             g(kExtraHistorySeconds) +
                                             " s kept, in steps of dt); "
                                             "the limit is " +
                                             g(kMaxHistorySteps) + " states: choose a larger dt"};
  }
  return std::nullopt;
}

}  // namespace balance::sim
